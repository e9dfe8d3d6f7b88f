<?xml version="1.0" encoding="UTF-8"?>
<!-- A deck "written by someone else": extra elements and attributes that demcal does not know.
     It must load, with a warning for each unknown element and attribute. -->
<deck format="demcal-deck" version="1" name="from another tool" generator="OtherTool 3.2">
  <metadata author="someone" created="2025-01-01"/>
  <materials units="SI">
    <material name="Sand" type="bulk" poisson="0.3" shear_modulus="10 MPa" density="2600" colour="#c2b280"/>
    <material name="Glass" type="equipment" poisson="0.22" shear_modulus="26 GPa" density="2500"/>
    <note>glass is soda-lime</note>
  </materials>
  <interactions>
    <interaction a="Sand" b="Sand" restitution="0.4" static_friction="0.55" rolling_friction="0.1" source="lab"/>
    <interaction a="Sand" b="Glass" restitution="0.5" static_friction="0.4"/>
  </interactions>
  <physics>
    <particle-particle>
      <model name="hertz-mindlin" version="2"/>
    </particle-particle>
  </physics>
  <particle-types>
    <particle-type name="Grain" material="Sand">
      <sphere position="0 0 0" radius="1 mm"/>
      <display shape="sphere"/>
    </particle-type>
  </particle-types>
  <geometries>
    <plane name="floor" material="Glass" point="0 0 0" normal="0 0 1" visible="true"/>
  </geometries>
  <simulation gravity="0 0 -9.81" time_step="1e-6 s" duration="0.5 s" save_interval="5 ms" threads="8"/>
  <post-processing/>
</deck>

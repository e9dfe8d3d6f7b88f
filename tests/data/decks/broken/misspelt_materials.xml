<?xml version="1.0" encoding="UTF-8"?>
<!-- Misspelt section: <material> for <materials>. One error, not one per reference to a material. -->
<deck format="demcal-deck" version="1" name="broken">
  <material>
    <material name="Grain" type="bulk" poisson="0.3" shear_modulus="10 MPa" density="2600"/>
    <material name="Steel" type="equipment" poisson="0.3" shear_modulus="80 GPa" density="7850"/>
  </material>
  <interactions>
    <interaction a="Grain" b="Grain" restitution="0.5" static_friction="0.5"/>
    <interaction a="Grain" b="Steel" restitution="0.5" static_friction="0.5"/>
  </interactions>
  <particle-types>
    <particle-type name="Ball" material="Grain">
      <sphere position="0 0 0" radius="1 mm"/>
    </particle-type>
  </particle-types>
  <geometries>
    <plane name="floor" material="Steel" point="0 0 0" normal="0 0 1"/>
  </geometries>
  <simulation gravity="0 0 -9.81" time_step="20 %" duration="1 s" save_interval="1 ms"/>
</deck>

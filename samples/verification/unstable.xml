<?xml version="1.0" encoding="UTF-8"?>
<!--
  Verification deck: the drop of drop.xml with a time step of 1 ms, about 200 times too large for
  the 0.25 ms Hertz contact. The sphere, 0.5 mm above the floor and moving down at 4 m/s, is 3.5 mm
  (70 % of its radius) deep in the floor after one step: `demcal simulate` must stop with exit code 3 and name body 0.
  Used by tests/cli/test_cli_simulate.cpp.
-->
<deck format="demcal-deck" version="1" name="unstable verification">
  <materials>
    <material name="Ball" type="bulk" poisson="0.25" shear_modulus="100 MPa" density="1000 kg/m3"/>
    <material name="Floor" type="equipment" poisson="0.25" shear_modulus="100 MPa" density="1000 kg/m3"/>
  </materials>
  <interactions>
    <interaction a="Ball" b="Ball" restitution="0.5" static_friction="0.3" rolling_friction="0"/>
    <interaction a="Ball" b="Floor" restitution="0.5" static_friction="0.3" rolling_friction="0"/>
  </interactions>
  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
    </particle-particle>
    <particle-geometry>
      <model name="hertz-mindlin"/>
    </particle-geometry>
  </physics>
  <particle-types>
    <particle-type name="ball" material="Ball">
      <sphere position="0 0 0" radius="5 mm"/>
    </particle-type>
  </particle-types>
  <geometries>
    <plane name="floor" material="Floor" point="0 0 0" normal="0 0 1"/>
  </geometries>
  <particles>
    <particle type="ball" position="0 0 5.5 mm" velocity="0 0 -4"/>
  </particles>
  <simulation gravity="0 0 -9.81" time_step="1 ms" duration="0.1 s" save_interval="10 ms"/>
</deck>

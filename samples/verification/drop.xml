<?xml version="1.0" encoding="UTF-8"?>
<!--
  Verification deck: one sphere thrown up from 100 mm (0.5 m/s up, 0.1 m/s sideways) falls onto a
  plane and bounces. Before the impact its centre follows the parabola
  z(t) = 0.1 + 0.5 t - 9.81 t^2 / 2 exactly (velocity Verlet integrates a constant force exactly);
  the rebound normal speed is e = 0.5 times the impact speed sqrt(0.5^2 + 2 g (0.1 - R)).
  The material is stiff enough (E = 250 MPa) that the contact (~0.25 ms) is short against the
  flight, and the fixed 2 us step resolves it with about a hundred steps.
  Used by tests/cli/test_cli_simulate.cpp.
-->
<deck format="demcal-deck" version="1" name="drop verification">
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
    <particle type="ball" position="0 0 100 mm" velocity="0.1 0 0.5" orientation="1 0 0 0"/>
  </particles>
  <simulation gravity="0 0 -9.81" time_step="2 us" duration="0.3 s" save_interval="1 ms"/>
</deck>

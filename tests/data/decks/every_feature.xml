<?xml version="1.0" encoding="UTF-8"?>
<!-- Every element and attribute the reader knows, with a variety of units. -->
<deck format="demcal-deck" version="1" name="every feature &amp; unit">
  <materials>
    <material name="Grain" type="bulk" poisson="0.25" shear_modulus="20 MPa" density="1.5 g/cm3"
              work_function="4.5 eV"/>
    <material name="Wall" type="equipment" poisson="0.29" youngs_modulus="200 GPa" density="7800 kg/m3"/>
  </materials>
  <interactions>
    <interaction a="Grain" b="Grain" restitution="0.5" static_friction="0.6" rolling_friction="0.1"/>
    <interaction a="Wall" b="Grain" restitution="1" static_friction="0" rolling_friction="0"/>
  </interactions>
  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
      <model name="jkr">
        <pair a="Grain" b="Grain" surface_energy="0 J/m2"/>
      </model>
      <model name="rolling-friction" type="type-c" damping="0.25"/>
    </particle-particle>
    <particle-geometry>
      <model name="hertz-mindlin"/>
      <model name="jkr">
        <pair a="Grain" b="Wall" surface_energy="120 mJ/m2"/>
      </model>
      <model name="rolling-friction" type="rvd"/>
    </particle-geometry>
  </physics>
  <particle-types>
    <particle-type name="Ball" material="Grain">
      <sphere position="0 0 0" radius="1.5 cm"/>
      <mass-properties mass="12 g" inertia="1e-6 1e-6 1e-6 kg m2" centre_of_mass="0 0 1 um"
                       volume="8e-6" principal_axes="0 0 0 2"/>
      <size-distribution type="table" scale="volume" basis="mass">
        <entry scale="0.9" percent="25"/>
        <entry scale="1" percent="50 %"/>
        <entry scale="1.1" percent="25"/>
      </size-distribution>
    </particle-type>
    <particle-type name="Pebble" material="Grain">
      <sphere position="0 0 0" radius="2 mm"/>
      <size-distribution type="lognormal" mean="1" std="0.2" max="2"/>
    </particle-type>
    <particle-type name="Rod" material="Grain">
      <sphere position="-1 0 0 mm" radius="1 mm"/>
      <sphere position="1 0 0 mm" radius="1 mm"/>
      <size-distribution type="uniform" min="0.9" max="1.1"/>
    </particle-type>
    <particle-type name="Dot" material="Grain">
      <sphere position="0 0 0" radius="500 um"/>
      <size-distribution type="fixed" mean="1.25"/>
    </particle-type>
  </particle-types>
  <geometries>
    <plane name="floor" material="Wall" point="0 0 -1 cm" normal="0 0 3">
      <rotation axis_point="0 0 0" axis="0 2 0" angular_velocity="30 rpm" start="500 ms" end="2 s"/>
    </plane>
    <box name="block" material="Wall" min="0 0 0" max="1 2 3 cm">
      <translation velocity="1 0 0 m/s" start="0 s"/>
      <rotation axis="1 0 0" angular_velocity="90 deg/s" start="1 s"/>
    </box>
    <cylinder name="drum" material="Wall" base="0 0 0" axis="1 1 0" radius="0.2" height="300 mm">
      <rotation axis_point="0 0 0" axis="1 1 0" angular_velocity="-2 rad/s" start="0" end="10 s"/>
    </cylinder>
  </geometries>
  <particles>
    <particle type="Ball" position="0 0 0.3" orientation="2 0 0 0" velocity="0 0 -1500 mm/s"
              angular_velocity="0 0 180 deg/s" scale="1.05"/>
    <particle type="Rod" position="1 2 3 cm"/>
    <factory type="Pebble" count="1000" seed="42" velocity="0 0 -0.5">
      <region-cylinder base="0 0 0.1" axis="0 0 1" radius="5 cm" height="10 cm"/>
    </factory>
    <factory type="Dot" number="7" seed="0">
      <region-box min="-1 -1 0 cm" max="1 1 2 cm"/>
    </factory>
  </particles>
  <simulation gravity="0 0 -9.81 m/s2" time_step="20 us" duration="2500 ms" save_interval="10 ms"/>
</deck>

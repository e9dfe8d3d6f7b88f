<?xml version="1.0" encoding="UTF-8"?>
<!-- The spec's skeleton made complete: every pair that can touch has its interaction. -->
<deck format="demcal-deck" version="1" name="kung pao chicken">
  <materials>
    <material name="Chicken" type="bulk" poisson="0.45" shear_modulus="1.19 MPa" density="1085 kg/m3"/>
    <material name="Peanut" type="bulk" poisson="0.3" shear_modulus="50 MPa" density="1.12 g/cm3"/>
    <material name="PMMA" type="equipment" poisson="0.35" shear_modulus="1.1 GPa" density="1190"/>
    <material name="Steel" type="equipment" poisson="0.3" youngs_modulus="210 GPa" density="7850"/>
  </materials>

  <interactions>
    <!-- one per unordered pair, a material with itself too -->
    <interaction a="Chicken" b="Chicken" restitution="0.3" static_friction="0.5" rolling_friction="0.05"/>
    <interaction a="Chicken" b="Peanut" restitution="0.35" static_friction="0.45"/>
    <interaction a="Peanut" b="Peanut" restitution="0.5" static_friction="0.4" rolling_friction="0.02"/>
    <interaction a="Chicken" b="PMMA" restitution="0.41" static_friction="0.308" rolling_friction="0.042"/>
    <interaction a="PMMA" b="Peanut" restitution="0.6" static_friction="0.3" rolling_friction="0.01"/>
    <interaction a="Chicken" b="Steel" restitution="0.4" static_friction="0.35"/>
    <interaction a="Peanut" b="Steel" restitution="0.62" static_friction="0.32"/>
  </interactions>

  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
      <model name="jkr">
        <pair a="Chicken" b="Chicken" surface_energy="0.88 J/m2"/>
        <pair a="Chicken" b="Peanut" surface_energy="350 mJ/m2"/>
      </model>
      <model name="rolling-friction" type="standard"/>
    </particle-particle>
    <particle-geometry>
      <model name="hertz-mindlin"/>
      <model name="rolling-friction" type="standard"/>
    </particle-geometry>
  </physics>

  <particle-types>
    <particle-type name="Cube" material="Chicken">
      <sphere position="-2 -2 0 mm" radius="3 mm"/>
      <sphere position="2 -2 0 mm" radius="3 mm"/>
      <sphere position="-2 2 0 mm" radius="3 mm"/>
      <sphere position="2 2 0 mm" radius="3 mm"/>
      <size-distribution type="normal" mean="1" std="0.1" min="0.8" max="1.2" scale="radius"/>
    </particle-type>
    <particle-type name="Peanut" material="Peanut">
      <sphere position="0 0 -2 mm" radius="3.5 mm"/>
      <sphere position="0 0 2 mm" radius="3.5 mm" contact_radius="3.6 mm"/>
      <mass-properties mass="0.44 g" inertia="1.1e-8 1.1e-8 0.8e-8"/>
    </particle-type>
  </particle-types>

  <geometries>
    <plane name="floor" material="PMMA" point="0 0 0" normal="0 0 1"/>
    <box name="board" material="PMMA" min="-0.1 -0.1 -0.01" max="0.1 0.1 0"/>
    <cylinder name="tube" material="Steel" base="0 0 0" axis="0 0 1" radius="25 mm" height="100 mm">
      <translation velocity="0 0 20 mm/s" start="1 s" end="6 s"/>
    </cylinder>
  </geometries>

  <particles>
    <particle type="Peanut" position="0 0 300 mm" orientation="1 0 0 0"
              velocity="0 0 0" angular_velocity="0 0 0" scale="1"/>
    <factory type="Cube" mass="250 g" seed="1">
      <region-box min="-30 -30 20 mm" max="30 30 120 mm"/>
    </factory>
  </particles>

  <simulation gravity="0 0 -9.81" time_step="20 %" duration="1 s" save_interval="1 ms"/>
</deck>

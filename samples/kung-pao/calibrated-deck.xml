<?xml version="1.0" encoding="UTF-8"?>
<!--
  What one whole run of samples/kung-pao/campaign.xml calibrated (2026-12-25, the engine of commit
  e4968fc, 6.4 hours on 2 cores), as demcal calibrate wrote it to DIR/calibrated-deck.xml. Its
  values beside the paper's, and every lab test re-run on it: docs/kung-pao-results.md, which also
  says how to re-run them (the preset "validations" with this deck).
-->
<deck format="demcal-deck" version="1" name="kung pao chicken">
  <materials>
    <material name="Chicken" type="bulk" poisson="0.45" shear_modulus="1190000 Pa" density="1085 kg/m3"/>
    <material name="Peanut" type="bulk" poisson="0.362" shear_modulus="13370000 Pa" density="748 kg/m3"/>
    <material name="Scallion" type="bulk" poisson="0.36" shear_modulus="7880000 Pa" density="1023 kg/m3"/>
    <material name="PMMA" type="equipment" poisson="0.35" shear_modulus="1.1e+09 Pa" density="1190 kg/m3"/>
    <material name="Steel304" type="equipment" poisson="0.29" shear_modulus="7.75e+10 Pa" density="7930 kg/m3"/>
  </materials>

  <interactions>
    <interaction a="Chicken" b="Chicken" restitution="0.42722520476089654" static_friction="1.148951139659851" rolling_friction="0.30484998214915193"/>
    <interaction a="Peanut" b="Peanut" restitution="0.5426763310361735" static_friction="0.8736929671849619" rolling_friction="0.0670282613415705"/>
    <interaction a="Scallion" b="Scallion" restitution="0.34662097600065456" static_friction="0.7806793089420301" rolling_friction="0.3348723425530708"/>
    <interaction a="Chicken" b="Peanut" restitution="0.5368650030058355" static_friction="0.6903530928329542" rolling_friction="0.2118691155304092"/>
    <interaction a="Chicken" b="Scallion" restitution="0.41628589672387295" static_friction="0.5010508637190462" rolling_friction="0.2947240826120091"/>
    <interaction a="Peanut" b="Scallion" restitution="0.25222334709241956" static_friction="0.585316762283771" rolling_friction="0"/>
    <interaction a="Chicken" b="PMMA" restitution="0.5354621574508227" static_friction="0.3308158893369666" rolling_friction="0.14641899899225463"/>
    <interaction a="Peanut" b="PMMA" restitution="0.38132077486880156" static_friction="0.47662038647865557" rolling_friction="0.15316599554047866"/>
    <interaction a="Scallion" b="PMMA" restitution="0.1652762678999832" static_friction="1.0285997147851909" rolling_friction="0.3104181665083089"/>
    <interaction a="Chicken" b="Steel304" restitution="0.417" static_friction="0.308" rolling_friction="0.042"/>
    <interaction a="Peanut" b="Steel304" restitution="0.252" static_friction="0.448" rolling_friction="0.224"/>
    <interaction a="Scallion" b="Steel304" restitution="0.118" static_friction="0.789" rolling_friction="0.159"/>
    <interaction a="PMMA" b="PMMA" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
    <interaction a="PMMA" b="Steel304" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
    <interaction a="Steel304" b="Steel304" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
  </interactions>

  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
      <model name="jkr">
        <pair a="Chicken" b="Chicken" surface_energy="1.6227605167377386 J/m2"/>
        <pair a="Peanut" b="Peanut" surface_energy="0 J/m2"/>
        <pair a="Scallion" b="Scallion" surface_energy="0.2910579017056969 J/m2"/>
        <pair a="Chicken" b="Peanut" surface_energy="0.19999999999999998 J/m2"/>
        <pair a="Chicken" b="Scallion" surface_energy="0.5999999999999999 J/m2"/>
        <pair a="Peanut" b="Scallion" surface_energy="0.4695797249783661 J/m2"/>
      </model>
      <model name="rolling-friction" type="rvd"/>
    </particle-particle>
    <particle-geometry>
      <model name="hertz-mindlin"/>
      <model name="rolling-friction" type="rvd"/>
    </particle-geometry>
  </physics>

  <particle-types>
    <particle-type name="Chicken" material="Chicken">
      <sphere position="-0.00416 -0.00281 -0.00213 m" radius="0.0045 m"/>
      <sphere position="-0.00416 -0.00281 0.00213 m" radius="0.0045 m"/>
      <sphere position="-0.00416 0.00281 -0.00213 m" radius="0.0045 m"/>
      <sphere position="-0.00416 0.00281 0.00213 m" radius="0.0045 m"/>
      <sphere position="0.00416 -0.00281 -0.00213 m" radius="0.0045 m"/>
      <sphere position="0.00416 -0.00281 0.00213 m" radius="0.0045 m"/>
      <sphere position="0.00416 0.00281 -0.00213 m" radius="0.0045 m"/>
      <sphere position="0.00416 0.00281 0.00213 m" radius="0.0045 m"/>
      <sphere position="0 0 0 m" radius="0.00663 m"/>
      <mass-properties mass="0.0033034 kg" inertia="9.673e-08 1.1864e-07 1.2822e-07 kg m2"/>
      <size-distribution type="normal" std="0.0762" min="0.7644" max="1.2217"/>
    </particle-type>
    <particle-type name="Peanut" material="Peanut">
      <sphere position="-0.00299 0 0 m" radius="0.00265 m"/>
      <sphere position="-0.00165 0 0 m" radius="0.00338 m"/>
      <sphere position="0 0 0 m" radius="0.00361 m"/>
      <sphere position="0.00165 0 0 m" radius="0.00338 m"/>
      <sphere position="0.00299 0 0 m" radius="0.00265 m"/>
      <size-distribution type="normal" std="0.1445" min="0.6809" max="1.3528"/>
    </particle-type>
    <particle-type name="Scallion" material="Scallion">
      <sphere position="-0.001285 0.00119 0 m" radius="0.00343 m"/>
      <sphere position="-0.001285 0 0.00119 m" radius="0.00343 m"/>
      <sphere position="-0.001285 -0.00119 0 m" radius="0.00343 m"/>
      <sphere position="-0.001285 0 -0.00119 m" radius="0.00343 m"/>
      <sphere position="0.001285 0.00119 0 m" radius="0.00343 m"/>
      <sphere position="0.001285 0 0.00119 m" radius="0.00343 m"/>
      <sphere position="0.001285 -0.00119 0 m" radius="0.00343 m"/>
      <sphere position="0.001285 0 -0.00119 m" radius="0.00343 m"/>
      <size-distribution type="normal" std="0.0524" min="0.8441" max="1.7487"/>
    </particle-type>
  </particle-types>

  <geometries>
    <plane name="board" material="PMMA" point="0 0 0 m" normal="0 0 1"/>
  </geometries>

  <particles>
    <particle type="Chicken" position="0 0 0.30663 m" orientation="1 0 0 0" velocity="0 0 0 m/s" angular_velocity="0 0 0 rad/s" scale="1"/>
  </particles>

  <simulation gravity="0 0 -9.81 m/s2" time_step="20 %" duration="1 s" save_interval="0.005 s"/>
</deck>

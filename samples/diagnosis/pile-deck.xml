<?xml version="1.0" encoding="UTF-8"?>
<!--
  The deck of the diagnosis' pile samples (samples/diagnosis/README.md): lentils poured from a
  funnel onto a PMMA plate, Hertz-Mindlin with EDEM's standard rolling friction, nothing else. The
  recordings pile-null and pile-adhesion were made by tools/recording_generator from THIS deck
  (pile-adhesion with one hidden effect); `demcal diagnose CASE/experiment.xml` should find which.

  Its own deck, not deck.xml's, for the time step: a pile is a hundred pieces for a second or two,
  and at deck.xml's fixed 1e-5 s one pile would cost seconds where the diagnosis runs dozens. Here the
  step is 20 % of the lentil's Rayleigh time, as EDEM users set it for bulk flows.
  The funnel is steel, the plate PMMA.
  The lentil: a lens 7.5 x 5 mm as two overlapping 5 mm spheres (a non-spherical piece: its random
  orientation in the funnel makes every seed's pile another pile, as in the lab), 0.14 g. Shear
  modulus reduced to 1 MPa, as EDEM users do for bulk flows (a dry lentil is far stiffer; a pile at
  rest does not depend on it).
-->
<deck format="demcal-deck" version="1" name="diagnosis pile samples">
  <materials>
    <material name="Lentil" type="bulk" poisson="0.3" shear_modulus="1 MPa" density="1300 kg/m3"/>
    <!-- PMMA plate: E ~ 3.0 GPa, nu 0.35 -> G = 1.1 GPa -->
    <material name="PMMA" type="equipment" poisson="0.35" shear_modulus="1.1 GPa" density="1190 kg/m3"/>
    <!-- The funnel (the repose rig takes the equipment named like steel): 304 stainless, as the
         seed paper's; E = 193 GPa, nu 0.29 -> G = 75 GPa -->
    <material name="Steel" type="equipment" poisson="0.29" shear_modulus="75 GPa" density="7900 kg/m3"/>
  </materials>
  <interactions>
    <interaction a="Lentil" b="PMMA" restitution="0.3" static_friction="0.5" rolling_friction="0.2"/>
    <interaction a="Lentil" b="Lentil" restitution="0.3" static_friction="0.5" rolling_friction="0.2"/>
    <interaction a="Lentil" b="Steel" restitution="0.3" static_friction="0.3" rolling_friction="0.1"/>
    <interaction a="PMMA" b="PMMA" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
    <interaction a="PMMA" b="Steel" restitution="0.6" static_friction="0.3" rolling_friction="0.01"/>
    <interaction a="Steel" b="Steel" restitution="0.6" static_friction="0.3" rolling_friction="0.01"/>
  </interactions>
  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
      <model name="rolling-friction" type="standard"/>
    </particle-particle>
    <particle-geometry>
      <model name="hertz-mindlin"/>
      <model name="rolling-friction" type="standard"/>
    </particle-geometry>
  </physics>
  <particle-types>
    <particle-type name="Lentil" material="Lentil">
      <sphere position="-1.25 0 0 mm" radius="2.5 mm"/>
      <sphere position="1.25 0 0 mm" radius="2.5 mm"/>
    </particle-type>
  </particle-types>
  <!-- Rayleigh time of a 2.5 mm sphere at G = 1 MPa, rho 1300, nu 0.3: 3.06e-4 s; 20 % of it. -->
  <simulation gravity="0 0 -9.81" time_step="6e-5 s" duration="1 s" save_interval="5 ms"/>
</deck>

<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kung Pao chicken: diced chicken, peanuts and diced scallion, after
  Song et al., "Calibration of DEM Parameters for Multi-Component Chinese Cuisine",
  Processes 2025, 13(7), 2241 (the seed paper; read with the corrections in README.md).

  This deck holds the paper's intrinsic properties and its calibrated EDEM 2023 values as
  START values for demcal's own calibration: our solver need not land on EDEM's numbers, it must
  land on the lab targets (samples/kung-pao/lab.xml). How the particle templates were built, and how
  close they come to the measured pieces: samples/kung-pao/README.md.

  Axes of every template: x = length (longest), y = width, z = height; the spheres are centred on
  the centre of mass and symmetric, so the template frame is the principal frame, as EDEM expects.

  The rigs (sliding, rolling, drop, repose) build their own scenes; the particle and plane at the end
  only make `demcal simulate deck.xml` do something meaningful: one diced chicken dropped on PMMA.
-->
<deck format="demcal-deck" version="1" name="kung pao chicken">
  <materials>
    <!-- Bulk: density by drainage (4 trials), shear modulus by texture analyser (TA.XT Plus, V-cutter),
         Poisson's ratio taken from the literature by the paper (section 3.2). E = 2 (1 + nu) G gives the
         paper's 3.45 / 36.42 / 21.43 MPa. -->
    <material name="Chicken"  type="bulk" poisson="0.45"  shear_modulus="1.19 MPa"  density="1085 kg/m3"/>
    <material name="Peanut"   type="bulk" poisson="0.362" shear_modulus="13.37 MPa" density="748 kg/m3"/>
    <material name="Scallion" type="bulk" poisson="0.36"  shear_modulus="7.88 MPa"  density="1023 kg/m3"/>

    <!-- Equipment. The paper gives no values for these; literature values, as EDEM users commonly
         enter them:
         PMMA (boards, the repose base): E ~ 3.0 GPa, nu 0.35 -> G = E / 2(1 + nu) = 1.1 GPa, 1190 kg/m3.
         AISI 304 stainless steel (the repose funnel): E ~ 200 GPa, nu 0.29 -> G = 77.5 GPa, 7930 kg/m3
         (data sheets give E 193-200 GPa, G 74.8-77.5 GPa by that relation).
         For the soft foods the contact stiffness is set by the food (1/E* sums the compliances), so
         these values barely matter: PMMA's compliance (1 - nu^2) / E is 0.13 % (chicken) to 1.2 %
         (peanut) of the food's, steel's 0.005 % to 0.05 %. -->
    <material name="PMMA"     type="equipment" poisson="0.35" shear_modulus="1.1 GPa"  density="1190 kg/m3"/>
    <material name="Steel304" type="equipment" poisson="0.29" shear_modulus="77.5 GPa" density="7930 kg/m3"/>
  </materials>

  <interactions>
    <!-- Every unordered pair of the five materials (15). Start values = the paper's calibrated EDEM
         results: static friction from the sliding-angle fits (3.2, Table 2), rolling friction from the
         rolling-distance fits (3.3, Table 3), restitution = Table 4's "Simulated (fitted) e" column. -->

    <!-- Same material: static friction 3.2.5, rolling friction 3.3.5, restitution Table 4. -->
    <interaction a="Chicken"  b="Chicken"  restitution="0.24"  static_friction="0.758" rolling_friction="0.196"/>
    <interaction a="Peanut"   b="Peanut"   restitution="0.345" static_friction="0.673" rolling_friction="0.146"/>
    <interaction a="Scallion" b="Scallion" restitution="0.202" static_friction="0.809" rolling_friction="0.085"/>

    <!-- Cross pairs. Each was measured twice (A on a B-cluster board and B on an A-board); the paper
         keeps the direction marked * in Tables 2 and 3:
           static friction  Chicken-Peanut   0.667  (peanut on chicken board)
                            Chicken-Scallion 0.602  (chicken on scallion board)
                            Peanut-Scallion  0.727  (peanut on scallion board)
           rolling friction Chicken-Peanut   0.247  (peanut on chicken board)
                            Chicken-Scallion 0.189  (scallion on chicken board)
                            Peanut-Scallion  0.083  (scallion on peanut board)
         The rolling values are the ones the paper's conclusions (3.3.5) list; in Table 3 they sit in
         the "experimental" column, the EDEM-fitted ones being 0.235 / 0.191 / 0.085. Either is only
         a start value. Restitution: Table 4's fitted column. -->
    <interaction a="Chicken" b="Peanut"   restitution="0.273" static_friction="0.667" rolling_friction="0.247"/>
    <interaction a="Chicken" b="Scallion" restitution="0.205" static_friction="0.602" rolling_friction="0.189"/>
    <interaction a="Peanut"  b="Scallion" restitution="0.12"  static_friction="0.727" rolling_friction="0.083"/>

    <!-- Food on PMMA: 3.2.1, 3.3.1, Table 4. -->
    <interaction a="Chicken"  b="PMMA" restitution="0.417" static_friction="0.308" rolling_friction="0.042"/>
    <interaction a="Peanut"   b="PMMA" restitution="0.252" static_friction="0.448" rolling_friction="0.224"/>
    <interaction a="Scallion" b="PMMA" restitution="0.118" static_friction="0.789" rolling_friction="0.159"/>

    <!-- Food on the steel funnel: not measured in the paper. We use the PMMA values (a smooth, dry
         equipment surface either way); the funnel only holds the pile until it is lifted at 20 mm/s. -->
    <interaction a="Chicken"  b="Steel304" restitution="0.417" static_friction="0.308" rolling_friction="0.042"/>
    <interaction a="Peanut"   b="Steel304" restitution="0.252" static_friction="0.448" rolling_friction="0.224"/>
    <interaction a="Scallion" b="Steel304" restitution="0.118" static_friction="0.789" rolling_friction="0.159"/>

    <!-- Equipment with equipment: geometries never collide with each other in a DEM run, so these
         three rows are never evaluated; they complete EDEM's interaction matrix. Values: dry PMMA on
         PMMA, static friction ~0.8 (engineering handbooks), restitution 0.6, rolling friction 0.01;
         the two steel rows take the PMMA values. -->
    <interaction a="PMMA"     b="PMMA"     restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
    <interaction a="PMMA"     b="Steel304" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
    <interaction a="Steel304" b="Steel304" restitution="0.6" static_friction="0.8" rolling_friction="0.01"/>
  </interactions>

  <physics>
    <particle-particle>
      <model name="hertz-mindlin"/>
      <!-- JKR surface energy, the sauce's cohesion. Same-material values from the single-material piles
           (4.1); cross pairs X1 = Chicken-Peanut, X2 = Chicken-Scallion, X3 = Peanut-Scallion from the
           mixture pile: steepest ascent (Table 5), Box-Behnken (Tables 6-7), optimum (Table 9 run 1,
           conclusions 2). -->
      <model name="jkr">
        <pair a="Chicken"  b="Chicken"  surface_energy="0.88 J/m2"/>
        <pair a="Peanut"   b="Peanut"   surface_energy="0.39 J/m2"/>
        <pair a="Scallion" b="Scallion" surface_energy="1.66 J/m2"/>
        <pair a="Chicken"  b="Peanut"   surface_energy="0.653 J/m2"/>
        <pair a="Chicken"  b="Scallion" surface_energy="1.1 J/m2"/>
        <pair a="Peanut"   b="Scallion" surface_energy="1.107 J/m2"/>
      </model>
      <!-- Rolling friction: EDEM's RVD model (relative velocity dependent; LIGGGHTS' cdt), not the
           paper's standard one, which opposes each piece's own spin: in a pile it holds back pieces
           that turn together, and a peanut pile stood 4 deg above the lab's at zero cohesion on the
           boards' values (docs/virtual-tests.md, repose). On a plate the two are the same torque;
           between two pieces RVD takes R*, so its food-food coefficients are about twice the
           paper's. The start values below are the paper's (standard) ones. -->
      <model name="rolling-friction" type="rvd"/>
    </particle-particle>
    <particle-geometry>
      <!-- The paper uses JKR for food on equipment too, but never states those surface energies (its
           calibration varied only the food-food pairs). We take 0 J/m2 for every food-equipment pair;
           JKR with zero surface energy is Hertz-Mindlin, so the chain simply has no JKR model. A
           calibration that needs adhesion to PMMA can add one (e.g. from a drop recording). -->
      <model name="hertz-mindlin"/>
      <model name="rolling-friction" type="rvd"/>
    </particle-geometry>
  </physics>

  <particle-types>
    <!-- Diced chicken: a rounded cuboid 17.32 x 14.62 x 13.26 mm (Table 1 means). Eight corner spheres
         of 4.5 mm touching the three faces of their corner (centres at half-size - 4.5 mm) and one
         core sphere of 6.63 mm (= half the height) filling the middle: 9 spheres, bounding box exactly
         the measured size. No symmetric arrangement of up to twelve spheres we searched reaches more than 81 % of
         the volume of the rounded dice we assume (edge radius 3 mm, 3045 mm3; README); these nine 79 %.
         Mass and inertia are therefore given explicitly, as those of the rounded dice at 1085 kg/m3,
         so the weight against the JKR pull-off force is the real piece's; contacts use the spheres. -->
    <particle-type name="Chicken" material="Chicken">
      <sphere position="-4.16 -2.81 -2.13 mm" radius="4.5 mm"/>
      <sphere position="-4.16 -2.81 2.13 mm" radius="4.5 mm"/>
      <sphere position="-4.16 2.81 -2.13 mm" radius="4.5 mm"/>
      <sphere position="-4.16 2.81 2.13 mm" radius="4.5 mm"/>
      <sphere position="4.16 -2.81 -2.13 mm" radius="4.5 mm"/>
      <sphere position="4.16 -2.81 2.13 mm" radius="4.5 mm"/>
      <sphere position="4.16 2.81 -2.13 mm" radius="4.5 mm"/>
      <sphere position="4.16 2.81 2.13 mm" radius="4.5 mm"/>
      <sphere position="0 0 0 mm" radius="6.63 mm"/>
      <!-- rounded dice 17.32 x 14.62 x 13.26 mm, edge radius 3 mm: V = 3044.6 mm3, principal moments
           about x, y, z in kg m2 (grid integration, README) -->
      <mass-properties mass="3.3034 g" inertia="9.673e-8 1.1864e-7 1.2822e-7"/>
      <!-- Scale factor ~ N(1, 1.32 / 17.32): the length's std / mean (README.md; Table 1's CV row is
           garbled). Caps: Table 1's min / max length over the mean, 13.24 / 17.32 and 21.16 / 17.32. -->
      <size-distribution type="normal" mean="1" std="0.0762" min="0.7644" max="1.2217" scale="radius"/>
    </particle-type>

    <!-- Peanut kernel: an ellipsoid 11.28 x 7.22 x 7.22 mm. Table 1 gives length and height only; we
         take width = height (a kernel's cross-section is nearly round; the prose's "width 7.22" is the
         same column). Five spheres on the long axis, radii 2.65 / 3.38 / 3.61 / 3.38 / 2.65 mm fitted
         to the ellipsoid (intersection over union 0.97, volume 98.7 % of the ellipsoid's 307.9 mm3). -->
    <particle-type name="Peanut" material="Peanut">
      <sphere position="-2.99 0 0 mm" radius="2.65 mm"/>
      <sphere position="-1.65 0 0 mm" radius="3.38 mm"/>
      <sphere position="0 0 0 mm"     radius="3.61 mm"/>
      <sphere position="1.65 0 0 mm" radius="3.38 mm"/>
      <sphere position="2.99 0 0 mm" radius="2.65 mm"/>
      <!-- N(1, 1.63 / 11.28); caps 7.68 / 11.28 and 15.26 / 11.28 (Table 1, length). -->
      <size-distribution type="normal" mean="1" std="0.1445" min="0.6809" max="1.3528" scale="radius"/>
    </particle-type>

    <!-- Diced scallion: a segment of the stalk, length 9.43 mm, diameter 9.24 mm (Table 1). In reality a
         short, partly hollow tube of leaf layers; the sauce fills it and it tumbles as one body, so we
         model its outside: a solid cylinder along x. Two rings of four 3.43 mm spheres (ring radius
         1.19 mm, rings at x = +-1.285 mm): bounding box exactly 9.43 x 9.24 x 9.24 mm, volume 73.6 % of
         the solid cylinder (632.3 mm3), the volume of a tube with a 4.7 mm bore. The paper gives no
         piece mass, so the spheres' own mass is kept (no mass-properties element). -->
    <particle-type name="Scallion" material="Scallion">
      <sphere position="-1.285 1.19 0 mm" radius="3.43 mm"/>
      <sphere position="-1.285 0 1.19 mm" radius="3.43 mm"/>
      <sphere position="-1.285 -1.19 0 mm" radius="3.43 mm"/>
      <sphere position="-1.285 0 -1.19 mm" radius="3.43 mm"/>
      <sphere position="1.285 1.19 0 mm" radius="3.43 mm"/>
      <sphere position="1.285 0 1.19 mm" radius="3.43 mm"/>
      <sphere position="1.285 -1.19 0 mm" radius="3.43 mm"/>
      <sphere position="1.285 0 -1.19 mm" radius="3.43 mm"/>
      <!-- N(1, 0.0524): Table 1's CV of the length (5.24 %). Caps 7.96 / 9.43 and 16.49 / 9.43
           (Table 1, length; the upper cap lies 14 std out and never acts). -->
      <size-distribution type="normal" mean="1" std="0.0524" min="0.8441" max="1.7487" scale="radius"/>
    </particle-type>
  </particle-types>

  <geometries>
    <!-- A PMMA board, the surface of the paper's drop test (3.4). -->
    <plane name="board" material="PMMA" point="0 0 0" normal="0 0 1"/>
  </geometries>

  <particles>
    <!-- One diced chicken, flat side down (height axis z vertical), its lowest point 300 mm above the
         board as in the paper's drop test: centre of mass at 300 + 13.26 / 2 = 306.63 mm. Released at
         rest, it hits the board after sqrt(2 * 0.3 / 9.81) = 0.247 s at 2.43 m/s. -->
    <particle type="Chicken" position="0 0 306.63 mm" orientation="1 0 0 0"
              velocity="0 0 0" angular_velocity="0 0 0" scale="1"/>
  </particles>

  <!-- 1 s covers the fall, the rebounds and the settling; 5 ms frames resolve the first rebound
       (a ~50 mm rebound at e = 0.41 lasts 0.2 s). -->
  <simulation gravity="0 0 -9.81" time_step="20 %" duration="1 s" save_interval="5 ms"/>
</deck>

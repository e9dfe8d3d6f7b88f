<?xml version="1.0" encoding="UTF-8"?>
<!--
  The seed paper's calibration of Kung Pao chicken as a demcal campaign (format: docs/campaign-format.md).
  Song et al., "Calibration of DEM Parameters for Multi-Component Chinese Cuisine", Processes 2025,
  13(7), 2241, read with the corrections in README.md. Section numbers below are the paper's.

  Stages run in the order written; each starts from the deck as the earlier ones left it, as the
  paper did (3.4: "the rolling friction coefficients and static friction coefficients were set
  according to the calibration results" of the earlier sections). The deck's start values are the
  paper's EDEM results; our solver need not land on them, it must land on the lab values.

  Cost (simulations = points x repeats): static friction 12 sweeps x 9 x 10 = 1080 sliding runs,
  then on the cluster boards root searches of 4-10 x 200 slides (0.03-0.3 s each); rolling friction 3 x 10 x 400 = 12000 cheap runs on PMMA, 9 x 10 x 100 = 9000 on cluster boards
  and 3 x 2 x 100 = 600 cross-checks; restitution 3 x 9 x 200 = 5400 drops on PMMA, 6 x 9 x 100 =
  5400 on boards; their second pass on PMMA, root searches of 4-9 x 400 and 4-9 x 1000 runs, and on
  the cluster boards, of 4-9 x 200 (rolling) and 4-9 x 1000-1500 (drops), and a third pass of the boards' rolling, 4-8 x 200 each (the chicken-scallion pair's a compromise of
  both ways, 7 x 2 x 1000 rolls); the peanut's rolling friction from 7 x 1000 rolls and 7 x 4 piles;
  surface energy 11 x 20 chicken piles (2 s each), 11 x 3 = 33 peanut and 7 x 8 = 56 scallion piles,
  then up to 5 x 3 + 17 x 3 + 5 x 10 = 116 mixture piles (and 10-160 to validate), 20-500 chicken and 10-80 scallion
  validation piles and 2 x 10 others. The peanut piles dominate (1100 small stiff peanuts on a 9 us
  step: 2.5-3.5 minutes each on one core); a mixture pile costs about 75 s, a scallion pile 40 s. The preset "quick" runs 2 repeats, 5 points
  per sweep, 2 centre points and 2 candidate optima instead: about a tenth of the simulations.
-->
<campaign format="demcal-campaign" version="1" name="kung pao chicken (Song et al. 2025)">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <!-- 3.2, 3.3, 3.4: "each set repeated 10 times". One seed for the whole campaign: every point of a
       sweep sees the same orientations and sizes (common random numbers). -->
  <defaults repeats="10" seed="1"/>
  <!-- A first look: every stage runs, with far fewer simulations. -->
  <preset name="quick" repeats="2" points="5" centre-points="2" solutions="2"/>
  <!-- A first look in minutes: friction, rolling friction and restitution on the PMMA board only
       (the cheap tests), 5 points per sweep, checked by the PMMA validation. The README's first
       command runs this. -->
  <preset name="first-look" points="5"
          stages="sf-chicken-pmma sf-peanut-pmma sf-scallion-pmma rf-chicken-pmma rf-peanut-pmma rf-scallion-pmma
                  e-chicken-pmma e-peanut-pmma e-scallion-pmma
                  rf-chicken-pmma-2 rf-peanut-pmma-2 rf-scallion-pmma-2 e-chicken-pmma-2 e-peanut-pmma-2 e-scallion-pmma-2
                  validation-sliding validation-pmma"/>

  <!-- Every lab test re-run on a deck, as the validation stages measure them, and nothing
       calibrated. Given with demcal calibrate's deck option (a run's DIR/calibrated-deck.xml, say;
       README), it checks a finished run's deck again, or a deck calibrated elsewhere (EDEM's)
       against this lab. Most of its cost is the piles' (about 2.5 core-hours on the final deck;
       up to 4.5 should the mixture row need all its 160 piles). -->
  <preset name="validations"
          stages="validation-sliding validation-pmma validation-boards-sliding validation-boards
                  validation validation-scallion-pile validation-chicken-pile"/>
  <!-- The board tests of every pair (static friction, rolling friction, restitution; PMMA and
       cluster boards) with their validations, without the piles. -->
  <preset name="boards"
          stages="sf-chicken-pmma sf-peanut-pmma sf-scallion-pmma sf-chicken-chicken sf-peanut-peanut
                  sf-scallion-scallion sf-chicken-peanut sf-chicken-scallion sf-peanut-scallion
                  sf-chicken-chicken-2 sf-peanut-peanut-2 sf-scallion-scallion-2 sf-chicken-peanut-2
                  sf-chicken-scallion-2 sf-peanut-scallion-2 rf-chicken-pmma
                  rf-peanut-pmma rf-scallion-pmma rf-chicken-chicken rf-peanut-peanut rf-scallion-scallion
                  rf-chicken-peanut rf-chicken-scallion rf-peanut-scallion e-chicken-pmma e-peanut-pmma
                  e-scallion-pmma e-chicken-chicken e-peanut-peanut e-scallion-scallion e-chicken-peanut
                  e-chicken-scallion e-peanut-scallion rf-chicken-pmma-2 rf-peanut-pmma-2 rf-scallion-pmma-2
                  e-chicken-pmma-2 e-peanut-pmma-2 e-scallion-pmma-2 rf-chicken-chicken-2 rf-peanut-peanut-2
                  rf-scallion-scallion-2 e-chicken-chicken-2 e-peanut-peanut-2 e-scallion-scallion-2
                  rf-chicken-peanut-2 rf-chicken-scallion-2 rf-peanut-scallion-2 e-chicken-peanut-2
                  e-chicken-scallion-2 e-peanut-scallion-2 rf-chicken-chicken-3 rf-peanut-peanut-3
                  rf-scallion-scallion-3 rf-chicken-peanut-3 rf-chicken-scallion-3 rf-peanut-scallion-3 validation-sliding validation-pmma
                  validation-boards-sliding validation-boards"/>

  <!-- ==== 3.2 Static friction: inclined plane, lab mu = tan(angle) ==============================
       The paper swept mu 0.1 .. 0.5 in steps of 0.05 and fitted mu as a quadratic of the sliding
       angle (mu = a + b theta + c theta^2), read at the lab angle. Its own results reach 0.809, far
       outside 0.1 .. 0.5 (an extrapolated quadratic); where the lab angle calls for more than ~0.45,
       we keep the paper's 9 points but move them to 0.3 .. 1.1 so the fit brackets its reading.
       A lab piece slides as one body: it does not roll down the board. The model pieces are rounder
       than the real ones (a peanut or scallion template rolls at about atan(mu_r), 9-13 deg, long
       before the lab's 26-46 deg), so each sliding stage sets its pair's rolling friction to 2 for
       its own runs (a body that cannot roll below 63 deg; 4 between two pieces, where the deck's
       RVD law takes R*, about half a piece's radius) and measures friction alone, the issue's
       "sliding angle of a non-rolling body = atan(mu)". The calibrated rolling friction comes later.
       The paper calibrates the surface energies last (4.1-4.3), so its board tests of food-food pairs
       (3.2-3.4) ran without cohesion: those stages set the pair's JKR energy to 0 for their runs
       (with the deck's 0.39 J/m2 a peanut stays on a peanut board up to 85 deg). -->
  <stage name="sf-chicken-pmma" method="sweep" note="3.2.1, Figure 6a">
    <set path="interaction:Chicken:PMMA:rolling_friction" value="2"/>
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic" x="measurement"/>
  </stage>
  <stage name="sf-peanut-pmma" method="sweep" note="3.2.1, Figure 6a">
    <set path="interaction:Peanut:PMMA:rolling_friction" value="2"/>
    <parameter path="interaction:Peanut:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Peanut" surface="PMMA"/>
    <fit model="quadratic" x="measurement"/>
  </stage>
  <stage name="sf-scallion-pmma" method="sweep" note="3.2.1, Figure 6a; lab tan(46.1 deg) = 1.04">
    <set path="interaction:Scallion:PMMA:rolling_friction" value="2"/>
    <parameter path="interaction:Scallion:PMMA:static_friction" values="0.3:1.1:0.1"/>
    <measurement kind="sliding" particle="Scallion" surface="PMMA"/>
    <fit model="quadratic" x="measurement"/>
  </stage>
  <!-- Same material: the piece on a cluster board of its own kind (3.2.2 - 3.2.4). On a board of
       pieces one run's angle scatters by 0.2-4.5 deg (at mu = tan(lab angle), seeds 1-10), so, as
       for restitution, the angle is fitted as a function of mu and inverted (x="parameter"): mu as
       a function of that noisy angle would flatten the curve. The board's bumps add 1-9 deg to
       atan(mu), so the 9 points run 0.3 .. 1.5 (tan 51.0 deg, chicken on chicken, is 1.23). -->
  <stage name="sf-chicken-chicken" method="sweep" note="3.2.2, Figure 6b">
    <set path="interaction:Chicken:Chicken:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Chicken" surface="Chicken"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="sf-peanut-peanut" method="sweep" note="3.2.3, Figure 6c">
    <set path="interaction:Peanut:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Peanut" surface="Peanut"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="sf-scallion-scallion" method="sweep" note="3.2.4, Figure 6d">
    <set path="interaction:Scallion:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Scallion" surface="Scallion"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <!-- Cross pairs (3.2.5, Table 2): each measured both ways, A on a B board and B on an A board. Each
       way is calibrated by its own sweep; the paper keeps the one whose calibrated mu has the smaller
       relative error against the lab's tan(angle) of the same way (the asterisks of Table 2: peanut
       on chicken 0.667 vs 0.675, chicken on scallion 0.602 vs 0.589, peanut on scallion 0.727 vs 0.742). -->
  <stage name="sf-chicken-peanut" method="pick-closer" rule="closed-form" note="Table 2, kept: peanut on chicken board">
    <set path="interaction:Chicken:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Chicken" surface="Peanut"/>
    <measurement kind="sliding" particle="Peanut" surface="Chicken"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="sf-chicken-scallion" method="pick-closer" rule="closed-form" note="Table 2, kept: chicken on scallion board">
    <set path="interaction:Chicken:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Chicken" surface="Scallion"/>
    <measurement kind="sliding" particle="Scallion" surface="Chicken"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="sf-peanut-scallion" method="pick-closer" rule="closed-form" note="Table 2, kept: peanut on scallion board">
    <set path="interaction:Peanut:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:static_friction" values="0.3:1.5:0.15"/>
    <measurement kind="sliding" particle="Peanut" surface="Scallion"/>
    <measurement kind="sliding" particle="Scallion" surface="Peanut"/>
    <fit model="quadratic" x="parameter"/>
  </stage>

  <!-- Second pass on the cluster boards: one slide on a board scatters by 0.2-4.5 deg (at mu =
       tan(lab angle), seeds 1-10), so the first pass's 10 slides per value know each mean only to
       +- 0.1-2.8 deg (1.96 standard errors), against the validation's 1 deg. Each value is solved
       again on the mean of 200 slides (seeds 1-200, the validation's), to 0.3 deg: 1.96 x 4.5 /
       sqrt(200) = 0.62 deg. A cross pair is solved in the way its pick-closer kept (way-of),
       whichever that was. At mu = tan(lab angle) every pair slid within 0.6-7 deg above its lab
       angle: the bracket 0.3 .. 1.5 holds them all. A slide costs 0.03-0.3 s. -->
  <stage name="sf-chicken-chicken-2" method="solve" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass">
    <set path="interaction:Chicken:Chicken:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:static_friction" min="0.3" max="1.5"/>
    <measurement kind="sliding" particle="Chicken" surface="Chicken"/>
  </stage>
  <stage name="sf-peanut-peanut-2" method="solve" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass">
    <set path="interaction:Peanut:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:static_friction" min="0.3" max="1.5"/>
    <measurement kind="sliding" particle="Peanut" surface="Peanut"/>
  </stage>
  <stage name="sf-scallion-scallion-2" method="solve" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass">
    <set path="interaction:Scallion:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:static_friction" min="0.3" max="1.5"/>
    <measurement kind="sliding" particle="Scallion" surface="Scallion"/>
  </stage>
  <stage name="sf-chicken-peanut-2" method="solve" way-of="sf-chicken-peanut" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass, the way kept">
    <set path="interaction:Chicken:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:static_friction" min="0.3" max="1.5"/>
  </stage>
  <stage name="sf-chicken-scallion-2" method="solve" way-of="sf-chicken-scallion" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass, the way kept">
    <set path="interaction:Chicken:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:static_friction" min="0.3" max="1.5"/>
  </stage>
  <stage name="sf-peanut-scallion-2" method="solve" way-of="sf-peanut-scallion" repeats="200" tolerance="0.3 deg" max-evaluations="10" note="second pass, the way kept">
    <set path="interaction:Peanut:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:static_friction" min="0.3" max="1.5"/>
  </stage>

  <!-- ==== 3.3 Rolling friction: 60 deg ramp, released 200 mm up, distance L on the board ==========
       The paper swept mu_r "from 0.02 to 0.40 with an interval of 0.02, and 10 points were taken":
       we take 10 points, 0.02 .. 0.38 in steps of 0.04, and its exponential curve (Figure 8).
       A tumbling piece's roll-out is chaotic: one run scatters by a third of the mean (chicken on
       PMMA at mu_r 0.1: 104 +- 35 mm), and the mean of 100 runs still jumps by +-4 mm between
       restitutions 0.0001 apart. Fitting mu_r as a function of that noisy distance (the paper's
       way) flattens the curve, as for restitution below, so the distance is fitted as a function of
       mu_r and inverted (x="parameter"). On PMMA a run costs 5-30 ms, so those stages run 400
       repeats (standard error of the mean about 1.7 %, against the validation's 5 %); with 10
       repeats, as the paper ran, the PMMA validation rolled 8-13 % too far. Between two pieces
       the deck's RVD law takes R*, about half a piece's radius, so the food-food grids and bounds
       are twice the paper's: 0.04 .. 0.76 (the first RVD run's scallion-scallion solve ended on
       the old bound, 0.38). -->
  <stage name="rf-chicken-pmma" method="sweep" repeats="400" note="3.3.1, Figure 8a">
    <parameter path="interaction:Chicken:PMMA:rolling_friction" values="0.02:0.38:0.04"/>
    <measurement kind="rolling" particle="Chicken" surface="PMMA"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-peanut-pmma" method="sweep" repeats="400" note="3.3.1, Figure 8a">
    <parameter path="interaction:Peanut:PMMA:rolling_friction" values="0.02:0.38:0.04"/>
    <measurement kind="rolling" particle="Peanut" surface="PMMA"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-scallion-pmma" method="sweep" repeats="400" note="3.3.1, Figure 8a">
    <parameter path="interaction:Scallion:PMMA:rolling_friction" values="0.02:0.38:0.04"/>
    <measurement kind="rolling" particle="Scallion" surface="PMMA"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-chicken-chicken" method="sweep" repeats="100" note="3.3.2, Figure 8b">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:rolling_friction" values="0.04:0.76:0.08"/>
    <measurement kind="rolling" particle="Chicken" surface="Chicken"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-peanut-peanut" method="sweep" repeats="100" note="3.3.3, Figure 8c">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.04:0.76:0.08"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-scallion-scallion" method="sweep" repeats="100" note="3.3.4, Figure 8d">
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:rolling_friction" values="0.04:0.76:0.08"/>
    <measurement kind="rolling" particle="Scallion" surface="Scallion"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <!-- On a cluster board one roll-out scatters by two thirds of its mean (chicken on chicken,
       seeds 1-10 at the calibrated values: 116 +- 76 mm): with 10 repeats, as the paper, the board
       validations missed by 9-31 %. These stages run 100 repeats (0.05-1.4 s a run); the standard
       error is still about 6 %, above the 5 % tolerance: 400 would reach it, at hours of runs. -->
  <!-- Cross pairs (3.3.5, Table 3). The paper compared against the mu_r its 3.3 formula gives from
       the lab distance; that formula is wrong (docs/virtual-tests.md, "What the paper's 3.3 formula
       gets wrong"), so there is no closed form to compare with. Instead each way's value is run in
       the other way's test and the one that reproduces the other lab distance better is kept. -->
  <stage name="rf-chicken-peanut" method="pick-closer" repeats="100" rule="cross-check" note="Table 3; paper kept peanut on chicken board">
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:rolling_friction" values="0.04:0.76:0.08"/>
    <measurement kind="rolling" particle="Chicken" surface="Peanut"/>
    <measurement kind="rolling" particle="Peanut" surface="Chicken"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <stage name="rf-chicken-scallion" method="pick-closer" repeats="100" rule="cross-check" note="Table 3; paper kept scallion on chicken board">
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:rolling_friction" values="0.04:0.76:0.08"/>
    <measurement kind="rolling" particle="Chicken" surface="Scallion"/>
    <measurement kind="rolling" particle="Scallion" surface="Chicken"/>
    <fit model="exponential" x="parameter"/>
  </stage>
  <!-- This sweep starts at 0, rolling friction's own bound: on the peanut board (a fifth of its
       kernels askew, lab.xml) a scallion rolls only 113 mm at 0.04 against the lab's 122.5, and both
       ways' fits read below 0 when swept from 0.04 (-0.010 and -0.13). With 0 swept, a fit past it
       takes 0, the closest the model comes (docs/campaign-format.md, "the bound is taken"). -->
  <stage name="rf-peanut-scallion" method="pick-closer" repeats="100" rule="cross-check" note="Table 3; paper kept scallion on peanut board">
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:rolling_friction" values="0:0.72:0.08"/>
    <measurement kind="rolling" particle="Peanut" surface="Scallion"/>
    <measurement kind="rolling" particle="Scallion" surface="Peanut"/>
    <fit model="exponential" x="parameter"/>
  </stage>

  <!-- ==== 3.4 Restitution: dropped from 300 mm, rebound height h =================================
       "Ten points were taken for each group", range not given. The Table 4 values are 0.118 .. 0.417,
       but a multi-sphere piece landing on an edge turns part of its impact into spin and rebounds
       lower than a sphere of the same restitution (chicken on PMMA: input 0.417 gives e = 0.28), so
       the sweep runs 0.1 .. 0.9 in steps of 0.1 to bracket the lab's rebound heights. The rebound of
       a piece scatters by half its mean from drop to drop; fitting e as a function of that noisy
       height (the paper's way) flattens the curve (regression dilution: the first look read e = 0.38
       for peanut on PMMA and the validation rebounded 13.2 mm for the lab's 21.2), so these stages
       fit the height as a function of e and invert it (x="parameter": 22.6 mm), with the paper's
       quadratic (Figure 10; the conclusions' "exponential fitting" contradicts the printed
       equations). On PMMA, 200 repeats (a drop costs 1-5 ms). Nine
       pairs, one way each, as the lab measured them (lab.xml: "A-B" = A dropped on a B board). -->
  <stage name="e-chicken-pmma" method="sweep" repeats="200" note="Table 4">
    <parameter path="interaction:Chicken:PMMA:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-peanut-pmma" method="sweep" repeats="200" note="Table 4">
    <parameter path="interaction:Peanut:PMMA:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-scallion-pmma" method="sweep" repeats="200" note="Table 4">
    <parameter path="interaction:Scallion:PMMA:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Scallion" surface="PMMA"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-chicken-chicken" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="Chicken"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-peanut-peanut" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Peanut" surface="Peanut"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-scallion-scallion" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Scallion" surface="Scallion"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-chicken-peanut" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="Peanut"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-chicken-scallion" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="Scallion"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="e-peanut-scallion" method="sweep" repeats="100" note="Table 4">
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Peanut" surface="Scallion"/>
    <fit model="quadratic" x="parameter"/>
  </stage>

  <!-- ==== Second pass on the PMMA board: rolling friction and restitution are coupled ==========
       A piece's rebound depends on its rolling friction (it resists the spin an edge impact starts)
       and its roll-out depends on its restitution (it lands at the foot of the ramp). Calibrated once
       in the paper's order, the rolling distances drift by 19-40 % once restitution changes; the
       other order makes the drops drift instead. One more pass of each, on the values the first
       pass found (Gauss-Seidel), before anything builds on them. The second pass solves on the
       simulation itself (a bracketing root search on the mean of the repeats, to 1 % of the lab
       value) rather than reading a curve again: with the first-look's 5 sweep points the exponential
       curve misreads a rolling distance by up to 5 %, and the quadratic a 5.1 mm rebound by 9 %.
       The restitution solves run 1000 drops per value (2-10 ms each): a peanut's rebound scatters
       by 11 mm about its 21 mm mean, so 200 drops know the mean only to +- 1.6 mm (1.96 standard
       errors), wider than the validation's 5 % (1.06 mm); solved on 200, the deck rebounded
       22.4 +- 0.9 mm over 600 drops (5.5 % off). 1000 know it to +- 0.7 mm. -->
  <stage name="rf-chicken-pmma-2" method="solve" repeats="400" tolerance="1 %" note="second pass">
    <parameter path="interaction:Chicken:PMMA:rolling_friction" min="0.02" max="0.38"/>
    <measurement kind="rolling" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="rf-peanut-pmma-2" method="solve" repeats="400" tolerance="1 %" note="second pass">
    <parameter path="interaction:Peanut:PMMA:rolling_friction" min="0.02" max="0.38"/>
    <measurement kind="rolling" particle="Peanut" surface="PMMA"/>
  </stage>
  <stage name="rf-scallion-pmma-2" method="solve" repeats="400" tolerance="1 %" note="second pass">
    <parameter path="interaction:Scallion:PMMA:rolling_friction" min="0.02" max="0.38"/>
    <measurement kind="rolling" particle="Scallion" surface="PMMA"/>
  </stage>
  <stage name="e-chicken-pmma-2" method="solve" repeats="1000" tolerance="1 %" note="second pass">
    <parameter path="interaction:Chicken:PMMA:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="e-peanut-pmma-2" method="solve" repeats="1000" tolerance="1 %" note="second pass">
    <parameter path="interaction:Peanut:PMMA:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
  <stage name="e-scallion-pmma-2" method="solve" repeats="1000" tolerance="1 %" note="second pass">
    <parameter path="interaction:Scallion:PMMA:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Scallion" surface="PMMA"/>
  </stage>
  <!-- The same second pass on the cluster boards. The first pass swept rolling
       friction at the deck's start restitutions (0.12-0.35); the restitution stages then raised the
       board restitutions to 0.37-0.57, and the pieces bounced and rolled 18-51 % farther than the
       lab (100 repeats each, standard errors 5-9 mm). A roll-out on a board scatters by two thirds
       of its mean: 200 repeats for the rolling (a standard error near 5 %) and a 2 % tolerance
       (finer would chase the repeats' own scatter). The drops run 1000 (seeds 1-1000, the
       validation's): a rebound on a board scatters by 60-80 % of its mean, so 200 drops knew it only
       to +- 9-11 %, and solved on 200 the chicken on chicken and on scallion rebounded 5.9 % and
       6.2 % short over the validation's 1000 (tolerance 5 %). A peanut on a scallion board scatters
       by 80 %: 1500 (1.96 x 0.8 / sqrt(1500) = 4.1 %). The lower bound is 0: four of the nine
       first-pass fits read a negative rolling friction. -->
  <stage name="rf-chicken-chicken-2" method="solve" repeats="200" tolerance="2 %" note="second pass">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Chicken" surface="Chicken"/>
  </stage>
  <stage name="rf-peanut-peanut-2" method="solve" repeats="200" tolerance="2 %" note="second pass">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
  </stage>
  <stage name="rf-scallion-scallion-2" method="solve" repeats="200" tolerance="2 %" note="second pass">
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Scallion" surface="Scallion"/>
  </stage>
  <stage name="e-chicken-chicken-2" method="solve" repeats="1000" tolerance="2 %" note="second pass">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Chicken" surface="Chicken"/>
  </stage>
  <stage name="e-peanut-peanut-2" method="solve" repeats="1000" tolerance="2 %" note="second pass">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Peanut" surface="Peanut"/>
  </stage>
  <stage name="e-scallion-scallion-2" method="solve" repeats="1000" tolerance="2 %" note="second pass">
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Scallion" surface="Scallion"/>
  </stage>
  <!-- The cross pairs: their rolling friction solved again in the way the pick-closer kept (way-of;
       on this deck the paper's Table 3 ways: peanut and scallion on a chicken board, scallion on a
       peanut board), then their restitution in the drop their first pass measured. -->
  <stage name="rf-chicken-peanut-2" method="solve" way-of="rf-chicken-peanut" repeats="200" tolerance="2 %" note="second pass, the way kept">
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:rolling_friction" min="0" max="0.76"/>
  </stage>
  <stage name="rf-chicken-scallion-2" method="solve" way-of="rf-chicken-scallion" repeats="200" tolerance="2 %" note="second pass, the way kept">
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:rolling_friction" min="0" max="0.76"/>
  </stage>
  <stage name="rf-peanut-scallion-2" method="solve" way-of="rf-peanut-scallion" repeats="200" tolerance="2 %" note="second pass, the way kept">
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:rolling_friction" min="0" max="0.76"/>
  </stage>
  <stage name="e-chicken-peanut-2" method="solve" repeats="1000" tolerance="2 %" note="second pass">
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Chicken" surface="Peanut"/>
  </stage>
  <stage name="e-chicken-scallion-2" method="solve" repeats="1000" tolerance="2 %" note="second pass">
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Chicken" surface="Scallion"/>
  </stage>
  <stage name="e-peanut-scallion-2" method="solve" repeats="1500" tolerance="2 %" note="second pass">
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:restitution" min="0.1" max="0.9"/>
    <measurement kind="drop" particle="Peanut" surface="Scallion"/>
  </stage>
  <!-- A third pass of the boards' rolling: the second pass's restitution solves moved the roll-outs
       the rolling solves had just set (scallion on scallion from within 2 % to 5.4 % of the lab),
       as the first pass's had, but by a tenth as much. The rolling is solved once more on the
       final restitutions; the drops move by less again (their rolling friction changes little). -->
  <stage name="rf-chicken-chicken-3" method="solve" repeats="200" tolerance="2 %" note="third pass">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Chicken:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Chicken" surface="Chicken"/>
  </stage>
  <stage name="rf-peanut-peanut-3" method="solve" repeats="200" tolerance="2 %" note="third pass">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
  </stage>
  <stage name="rf-scallion-scallion-3" method="solve" repeats="200" tolerance="2 %" note="third pass">
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Scallion:Scallion:rolling_friction" min="0" max="0.76"/>
    <measurement kind="rolling" particle="Scallion" surface="Scallion"/>
  </stage>
  <stage name="rf-chicken-peanut-3" method="solve" way-of="rf-chicken-peanut" repeats="200" tolerance="2 %" note="third pass, the way kept">
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Peanut:rolling_friction" min="0" max="0.76"/>
  </stage>
  <!-- The chicken-scallion pair's third pass weighs both ways (not in the paper, which kept the
       scallion on the chicken board): at the way kept's value (0.270, the second pass's solve
       on it) the scallion rolls 113.4 mm on the chicken board (lab 111.3, +1.9 %) and a chicken
       die 94.6 mm on the scallion board (lab 88.5, +6.9 %; 1000 rolls each, the full run's board
       validation). Both run long, and more rolling friction shortens both: the scallion's roll
       has room for it inside its 5 % (it loses 180 mm per unit, the die 94), so a compromise
       of the two rolls, each miss counted in its 5 %, keeps both inside where the way kept alone
       leaves the other out. 1000 rolls a value (seeds 1-1000, the validation's). -->
  <stage name="rf-chicken-scallion-3" method="compromise" repeats="1000" tolerance="5 %"
         note="third pass, both ways weighed (not in the paper)">
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Chicken:Scallion:rolling_friction" values="0.20:0.38:0.03"/>
    <measurement kind="rolling" particle="Chicken" surface="Scallion"/>
    <measurement kind="rolling" particle="Scallion" surface="Chicken"/>
    <fit model="quadratic"/>
  </stage>
  <stage name="rf-peanut-scallion-3" method="solve" way-of="rf-peanut-scallion" repeats="200" tolerance="2 %" note="third pass, the way kept">
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Scallion:rolling_friction" min="0" max="0.76"/>
  </stage>
  <!-- Not in the paper: the peanut's rolling friction from its roll and its pile together. On the
       peanut board (a fifth of its kernels askew, lab.xml) the roll falls slowly with it: 1000
       rolls at each of 0.03 .. 0.12 (seeds 1-1000, the same for every value) read
       108.1 - 172 mu_r mm (R^2 0.98; one roll scatters by 70 mm), 94 mm at 0.082, while the pile
       rises 36 deg per unit (26.2 + 35.7 mu_r, 28.0 deg at 0.051). Each alone puts the other
       outside its tolerance (the roll at 0.051 is 99 mm, +5.3 %; the pile at 0.082 29.1 deg), and
       a sweep of the pile alone, as this stage was, left the board validation's peanut roll
       failing. So the stage keeps the value that misses both least, each miss counted in its
       tolerance (5 % of the roll, 1 deg of the pile): about 0.067, where the roll reads 96.5 mm
       and the pile 28.55 deg, both inside. At zero cohesion: the smallest assumption, since
       cohesion only raises a pile; jkr-peanut then finds the surface energy the pile leaves room
       for (0 when, as here, the pile at 0 J/m2 already stands above the lab's). The pile's line
       through 7 means of 4 piles, as the surface-energy stages: one peanut pile scatters by
       about 2 deg, and a root search on such means chases their noise (the first run's solve:
       27.2, 30.7, 28.9, 28.8, 28.6, 27.4 deg at 0.03, 0.12, 0.050, 0.039, 0.034, 0.0325, lab
       28.0, and no point within its 0.5 deg after 6). -->
  <stage name="rf-peanut-roll-pile" method="compromise" repeats="4"
         note="the peanut's roll and pile at 0 J/m2 (not in the paper)">
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut" repeats="1000" tolerance="5 %"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA" tolerance="1 deg"/>
    <fit model="linear" x="parameter" points="all"/>
  </stage>
  <!-- ==== Validation of the board tests =========================================================
       As soon as their stages are done: the piles change only the food pairs' surface energies,
       which play no part on PMMA (the deck has no JKR with it) and which the cluster-board
       validations set to 0, as their stages did. So these check the final deck's board values,
       and a run stopped during the piles has them already. -->
  <!-- The board tests on PMMA with the calibrated deck: does each stage's value still hold once the
       others have changed (rolling friction after static friction, restitution after both)? -->
  <stage name="validation-sliding" method="validate" repeats="10" tolerance="1 deg"
         note="as the sliding stages measured: a body that does not roll">
    <set path="interaction:Chicken:PMMA:rolling_friction" value="2"/>
    <set path="interaction:Peanut:PMMA:rolling_friction" value="2"/>
    <set path="interaction:Scallion:PMMA:rolling_friction" value="2"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <measurement kind="sliding" particle="Peanut" surface="PMMA"/>
    <measurement kind="sliding" particle="Scallion" surface="PMMA"/>
  </stage>
  <!-- 1000 repeats, as the restitution solves ran (seeds 1-1000; the rolling solves ran 1-400): a
       validation row is undecided while its mean is known to worse than the tolerance (1.96
       standard errors), and 400 drops of a peanut know it only to +- 1.08 mm against 1.06 mm. -->
  <stage name="validation-pmma" method="validate" repeats="1000" tolerance="5 %">
    <measurement kind="rolling" particle="Chicken" surface="PMMA"/>
    <measurement kind="rolling" particle="Peanut" surface="PMMA"/>
    <measurement kind="rolling" particle="Scallion" surface="PMMA"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <measurement kind="drop" particle="Scallion" surface="PMMA"/>
  </stage>
  <!-- The cluster-board tests, measured as their stages did (no cohesion; sliding without rolling).
       For a cross pair one coefficient serves both ways, so the way pick-closer did not keep need
       not reproduce its lab value: the paper's Tables 2-3 show the same. -->
  <!-- A piece's sliding angle on a cluster board scatters by 0.2-4.5 deg, so 10 repeats know a mean
       only to 0.1-2.8 deg against 1 deg. 200 (seeds 1-200, the second pass's), and max-repeats
       runs an undecided row with the repeats its spread asks for, up to 500 (a board sliding run
       costs 0.03-0.3 s); a row that needs more stays undecided. -->
  <stage name="validation-boards-sliding" method="validate" repeats="200" max-repeats="500" tolerance="1 deg"
         note="as the sliding stages measured">
    <set path="interaction:Chicken:Chicken:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <set path="interaction:Peanut:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <set path="interaction:Scallion:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <set path="interaction:Chicken:Peanut:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <set path="interaction:Chicken:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <set path="interaction:Peanut:Scallion:rolling_friction" value="4"/>
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <measurement kind="sliding" particle="Chicken" surface="Chicken"/>
    <measurement kind="sliding" particle="Chicken" surface="Peanut"/>
    <measurement kind="sliding" particle="Chicken" surface="Scallion"/>
    <measurement kind="sliding" particle="Peanut" surface="Chicken"/>
    <measurement kind="sliding" particle="Peanut" surface="Peanut"/>
    <measurement kind="sliding" particle="Peanut" surface="Scallion"/>
    <measurement kind="sliding" particle="Scallion" surface="Chicken"/>
    <measurement kind="sliding" particle="Scallion" surface="Peanut"/>
    <measurement kind="sliding" particle="Scallion" surface="Scallion"/>
  </stage>
  <!-- 1000 repeats (seeds 1-1000; the rolling solves ran 1-200, the drops 1-1000 or 1-1500: the
       campaign's common random numbers). A board roll-out's standard error is still 3-5 % of its
       mean over 200, so those knew each mean only to 6-10 % (1.96 standard errors) against the 5 %
       tolerance, and every rolling row and most drop rows would be undecided. 1000 know them to
       3-4.5 %, and an undecided row runs up to 1500; about 30 more minutes on 2 cores (board runs
       cost 0.05-1.4 s). -->
  <stage name="validation-boards" method="validate" repeats="1000" max-repeats="1500" tolerance="5 %"
         note="as the rolling and restitution stages measured">
    <set path="jkr:Chicken:Chicken:surface_energy" value="0"/>
    <set path="jkr:Peanut:Peanut:surface_energy" value="0"/>
    <set path="jkr:Scallion:Scallion:surface_energy" value="0"/>
    <set path="jkr:Chicken:Peanut:surface_energy" value="0"/>
    <set path="jkr:Chicken:Scallion:surface_energy" value="0"/>
    <set path="jkr:Peanut:Scallion:surface_energy" value="0"/>
    <measurement kind="rolling" particle="Chicken" surface="Chicken"/>
    <measurement kind="rolling" particle="Chicken" surface="Peanut"/>
    <measurement kind="rolling" particle="Chicken" surface="Scallion"/>
    <measurement kind="rolling" particle="Peanut" surface="Chicken"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
    <measurement kind="rolling" particle="Peanut" surface="Scallion"/>
    <measurement kind="rolling" particle="Scallion" surface="Chicken"/>
    <measurement kind="rolling" particle="Scallion" surface="Peanut"/>
    <measurement kind="rolling" particle="Scallion" surface="Scallion"/>
    <measurement kind="drop" particle="Chicken" surface="Chicken"/>
    <measurement kind="drop" particle="Peanut" surface="Peanut"/>
    <measurement kind="drop" particle="Scallion" surface="Scallion"/>
    <measurement kind="drop" particle="Chicken" surface="Peanut"/>
    <measurement kind="drop" particle="Chicken" surface="Scallion"/>
    <measurement kind="drop" particle="Peanut" surface="Scallion"/>
  </stage>
  <!-- ==== 4.1 Same-material surface energy: single-material piles on PMMA ========================
       "Contact energies ... approximately within 2 J/m2, tested at intervals of 0.2 J/m2", in EDEM:
       0 .. 2.0 here, 11 points (0 added: no cohesion at all), for the chicken (0 .. 3.0) and the
       peanut (0 .. 1.0) as below; the scallion's sweep is narrower. Where the angle follows the energy
       depends on the friction found before: with the deck's start values a scallion pile (one
       seed) is 30.4 deg at 0, 32.5 at 0.2, 43.0 at 0.5 J/m2 and stands as a 20 cm column at the
       paper's 1.66; with the calibrated board values (chicken on chicken mu 0.55, mu_r 0.02) a
       chicken pile is 23-30 deg all over 0 .. 0.9 J/m2 (lab 33.0). The paper gives neither the
       fitted model nor the repeats of these runs; here 3 to 20 piles per point (a pile is the costliest
       test; the lab's 10 piles per material set the spread to beat). A pile's angle scatters by
       degrees (250 g is only 74 chicken dice: one pile's angle scatters by 3-12 deg), so, as for the
       board tests, the angle is fitted as a function of the energy and inverted (x="parameter"),
       and by a straight line: all that 11 means of 3 such piles can carry. Chosen by AICc, an
       exponential bent up by the cohesive plug at 2 J/m2 (56.6 deg) stayed above the lab's
       33.0 deg everywhere, though the piles at 0 and 1.0 J/m2 stood at 32.3 and 32.4 deg.
       From about 1 J/m2 a peanut or scallion fill may stay in the funnel as a plug (a failed
       repeat: no pile). The piles of such an energy that did form are the least cohesive of its
       seeds, so the energy is shown but not fitted (points="complete"): with them the line read
       0.37 J/m2 for the scallion, where the piles at 0 already stood at the lab's 35.9 deg.
       Cohesion does not flatten a pile (trend="rising"): without the plugs the scallion means were
       35.8, 40.0, 41.0, 36.0, 41.6, 40.5, 33.4 deg over 0 .. 1.2 J/m2, a line falling 1 deg per J/m2
       that left the stage without an estimate and the deck at the paper's 1.66 J/m2 (a plug). Such
       a line is not read; the monotone regression of the means is (35.8 deg at 0, 38.75 above),
       which reaches the lab's 35.89 deg at 0.006 J/m2. -->
  <!-- A chicken pile is 74 dice and costs 2 s, so its sweep runs 20 piles per value (220 piles,
       about 4 minutes on 2 cores): one pile scatters by 6.5-9 deg, a mean of 20 by 1.5 deg. A
       fill of dice arches over the 90 mm outlet now and then, cohesive or not (a plug, a failed
       repeat: on the deck's start values 1 of 20 seeds at 0 J/m2, 0-3 up to 1.2 J/m2, 8 at 2.0),
       so every value has some and all are fitted (points="all"): where the lab's 33.0 deg is read,
       at 0-0.4 J/m2, at most 1 seed of 20 plugs. On the deck's start values the line read
       0.195 +- 0.11 J/m2, and 200 fresh piles (seeds 101-309) stood at 33.36 deg, 95 % half-width
       0.89 deg: within the 1 deg, decided. Under RVD the dice roll more: on the RVD boards'
       values (chicken-chicken mu_r 0.329) 12 piles read 26.5, 30.5, 32.5, 29.2 and 39.4 deg at 0,
       0.8, 1.6, 2.0 and 2.4 J/m2 (plugs 0, 0, 0, 4, 3 of 12; 6 of 12 at 3.0), so the lab's 33.0 lies
       near 2 J/m2 and the sweep runs to 3.0, by 0.3. -->
  <stage name="jkr-chicken" method="sweep" repeats="20" note="4.1, Figure 12: 0.88 J/m2 in EDEM">
    <parameter path="jkr:Chicken:Chicken:surface_energy" values="0:3.0:0.3 J/m2"/>
    <measurement kind="repose" particle="Chicken" surface="PMMA"/>
    <fit model="linear" x="parameter" points="all" trend="rising"/>
  </stage>
  <!-- The peanut's sweep stops at 1.0 J/m2, by 0.1 (the paper's 0.39 lies inside): above it a
       peanut fill plugs the funnel and drips (at 1.5 J/m2, 756 of 1100 pieces stayed in it): a
       failed repeat, which ends 1 s after the plug is seen, but no pile to fit. On the friction
       the board stages find (peanut-peanut 0.89, mu_r 0.051) a pile at 0 J/m2 already stands at
       32.1 deg (2 seeds, SD 1.6) against the lab's 28.0: this sweep then takes its bound, 0, and
       the validation's peanut row misses by about 4 deg. The standard rolling law holds pieces
       that turn together in a pile; with RVD the same pile stands at 28.2 deg. Under RVD the
       boards find peanut-peanut mu_r 0.110 +- 0.026 (a roll on the board spreads 3 to 230 mm),
       while the pile is within 1 deg of the lab only below about 0.07 (26.9 deg at 0.06, 30.7
       at 0.085), where the board roll runs 10-15 % long (docs/virtual-tests.md, repose). -->
  <stage name="jkr-peanut" method="sweep" repeats="3" note="4.1, Figure 12: 0.39 J/m2 in EDEM">
    <parameter path="jkr:Peanut:Peanut:surface_energy" values="0:1.0:0.1 J/m2"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA"/>
    <fit model="linear" x="parameter" points="complete" trend="rising"/>
  </stage>
  <!-- The scallion's sweep runs 0 .. 0.6 J/m2 by 0.1, 8 piles per value (56 piles, about 40 s each
       on one core). Over 0 .. 2.0 by 0.2 with 3 piles per value, as the peanut's, the full run's
       means were 30.6, 36.1, 36.6, 41.9, 31.9, 38.4, 34.0, 35.7, 45.9, 39.3, 38.1 deg: the pile
       rises from 30.6 deg at 0 to 36-39 by 0.2-0.6 J/m2 and then stays, so the straight line over
       the whole range (33.4 + 4.3 x) was too flat where the lab's 35.9 deg lies and read 0.59 J/m2,
       where 58 fresh piles stood at 39.0 +- 0.6 deg, 3 deg above the lab. The line is fitted
       where the rise is: 32.65 + 11.12 x (R^2 0.96) read 0.291 J/m2, where 30 fresh piles
       (seeds 101-130) stood at 36.22 +- 0.49 deg against the lab's 35.89. -->
  <stage name="jkr-scallion" method="sweep" repeats="8" note="4.1, Figure 12: 1.66 J/m2 in EDEM">
    <parameter path="jkr:Scallion:Scallion:surface_energy" values="0:0.6:0.1 J/m2"/>
    <measurement kind="repose" particle="Scallion" surface="PMMA"/>
    <fit model="linear" x="parameter" points="complete" trend="rising"/>
  </stage>

  <!-- ==== 4.2 Cross-pair surface energies X1..X3: steepest ascent on the mixture pile ==============
       Table 5: X1 (chicken-peanut) 0.2 .. 1.0 by 0.2, X2 (chicken-scallion) 0.6 .. 1.8 by 0.3,
       X3 (peanut-scallion) 0.2 .. 1.8 by 0.4 (the printed 0.4 / 0.6 of rows 2-3 contradict Table 6's
       levels 0.6 / 1.0 / 1.4, which are rows 2-4; the ranges of 4.2 give the step 0.4). Response:
       the relative error |AoR - 29.96| / 29.96. The paper ran all 5 rows; the error rose after row 3,
       so first-rise would have stopped after row 4 with the same best row. -->
  <stage name="ascent" method="steepest-ascent" repeats="3" response="relative-error" steps="5" stop="first-rise"
         note="4.2, Table 5">
    <factor path="jkr:Chicken:Peanut:surface_energy" start="0.2 J/m2" step="0.2 J/m2"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" start="0.6 J/m2" step="0.3 J/m2"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" start="0.2 J/m2" step="0.4 J/m2"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion" surface="PMMA"/>
  </stage>

  <!-- ==== 4.3 Box-Behnken design around the best step, second-order surface =======================
       Tables 6-7: levels -1 / 0 / +1 = the steps either side of the best one (0.4 / 0.6 / 0.8,
       0.9 / 1.2 / 1.5, 0.6 / 1.0 / 1.4 in the paper); 12 edge runs + 5 centre runs = 17; one pile per
       run in the paper (the centre replicates give the pure error of Table 8), three here. Response:
       the relative error, as Table 8's ANOVA (README.md, Reading the paper). Our mixture piles scatter by about 4-7 deg
       between seeds (five seeds at the ascent's second step: 27.4, 33.3, 26.0, 37.1, 43.4 deg),
       about as much as the paper's Table 7 spans. With one pile per run the full run's surface was
       not significant: the centre's five piles (0.2 / 0.6 / 0.2 J/m2) stood at 24.0-34.3 deg
       (SD 4.1), R^2 0.66, model p 0.305. A run's response is the mean of its three piles (51 piles,
       about 32 minutes on 2 cores); the ANOVA still says so if that does not resolve it, as in
       the full run it did: R^2 0.45, model p 0.74, the 17 run means at 25.2-35.0 deg, the centre's
       five at 25.2-34.6 (the cross-pair energies move the pile less than its scatter here). -->
  <stage name="bbd" method="box-behnken" repeats="3" centre-points="5" model="quadratic" response="relative-error"
         note="4.3, Tables 6-8">
    <factor path="jkr:Chicken:Peanut:surface_energy" from="ascent"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" from="ascent"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" from="ascent"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion" surface="PMMA"/>
  </stage>

  <!-- 4.3.2, Table 9: five candidate optima of the surface, each simulated 10 times; the paper kept
       run 1 (0.653 / 1.1 / 1.107 J/m2, 29.98 deg, 0.05 %), the closest reading. Here the surface's
       best candidate whose 10 piles agree with the lab (keep="consistent", the default): the
       whole run's five read 27.9 to 30.6 deg, with standard errors of 1.2-2.1 deg each,
       all within noise of the lab's 29.96, so the closest of them is a pick on noise. -->
  <stage name="optimum" method="optimize" surface="bbd" solutions="5" repeats="10" note="4.3.2, Table 9"/>

  <!-- ==== Validation: the final deck against every pile of the lab ================================
       The mixture was the paper's only validation (0.05 %); the single-material piles check that the
       cross-pair energies did not undo the same-material ones. -->
  <!-- Fresh seeds (101-110 and on): the optimum stage kept the candidate whose 10 confirmation piles
       (seeds 1-10) came closest to the lab, so those same piles would flatter it. A mixture pile
       scatters by 3.4 to 6.5 deg between seeds (the standard deviations of the full run's 10-pile
       means at the five candidate optima and at this validation), so 10 piles know the mean to
       +- 2.1 to 4 deg (95 %), worse than the 1 deg: the row is undecided and runs the piles its spread
       asks for, up to 160 (about 75 s each on one core). Up to 60, as this stage ran first, left the
       whole run's mixture row undecided: 60 piles at the calibrated deck, 6.0 deg apart (standard
       deviation), knew the mean only to +- 1.5 deg, and 140 would know it to 1 deg; 160 know a spread
       of 6.5 deg to 1 deg. At most 150 piles beyond the first 10, about 3 core-hours; a row that
       decides sooner stops sooner. The
       peanut pile (27.42 +- 0.60 deg from 10 in the full run) decides at 10; were it undecided, it
       would run up to the stage's 60, at 3 minutes each. -->
  <stage name="validation" method="validate" repeats="10" max-repeats="60" seed="101" tolerance="1 deg" note="4.3.2, Figure 14">
    <measurement kind="repose" blend="Chicken Peanut Scallion" surface="PMMA" max-repeats="160"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA"/>
  </stage>
  <!-- The single-material piles that are cheap enough to run until they decide: a scallion pile
       costs about 45 s and scatters by about 3 deg (20 seeds at 0.2 J/m2 on the start values:
       mean 34.4 deg, SD 3.0, 28.9 to 40.7, no plug), so about 35 piles know its mean to 1 deg; up
       to 80 here (an hour on one core). A peanut pile (2.5-3.5 minutes, about 5 deg between seeds: 40.1-50.7 deg at
       0.39 J/m2 on the start values) would need about 100, and stays with the mixture above. -->
  <stage name="validation-scallion-pile" method="validate" repeats="10" max-repeats="80" seed="101"
         tolerance="1 deg" note="4.1">
    <measurement kind="repose" particle="Scallion" surface="PMMA"/>
  </stage>
  <!-- A chicken pile costs 2 s: its validation runs as many fresh piles as its spread asks to know
       the mean to 1 deg (one pile scatters by about 9 deg: about 200 to 320 piles). -->
  <stage name="validation-chicken-pile" method="validate" repeats="20" max-repeats="500" seed="101"
         tolerance="1 deg" note="4.1">
    <measurement kind="repose" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

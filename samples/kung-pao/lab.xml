<?xml version="1.0" encoding="UTF-8"?>
<!--
  Lab measurements of Kung Pao chicken (diced chicken, peanut, diced scallion), from
  Song et al., Processes 2025, 13(7), 2241, read with the corrections in README.md. Format:
  docs/lab-format.md. Each <measurement> is the mean over its trials; the set-ups are the paper's.
  Material names are those of samples/kung-pao/deck.xml. A bulk material as a surface means a
  "cluster board": a board covered with pieces of that material (the paper's Figure 5).
-->
<lab format="demcal-lab" version="1" name="kung pao chicken"
     reference="Song H. et al., Calibration of DEM Parameters for Multi-Component Chinese Cuisine, Processes 2025, 13(7), 2241, doi:10.3390/pr13072241">
  <materials>
    <!-- Density: drainage, mean of 4 trials (3.1). Moisture: forced-air drying (3.1). Shear modulus:
         texture analyser (3.2). Poisson's ratio: taken from the literature by the paper, not measured.
         Sizes: 50 pieces per material, vernier caliper (2.2); mean and std from the prose of 2.2 where
         it is right, min and max from Table 1 (whose column headers are garbled: chicken L, W; peanut
         L, H; scallion L, H; README.md). -->
    <material name="Chicken" density="1085 kg/m3" moisture="35.29 %" shear_modulus="1.19 MPa" poisson="0.45">
      <size axis="length" mean="17.32 mm" std="1.32 mm" min="13.24 mm" max="21.16 mm" samples="50"/>
      <size axis="width"  mean="14.62 mm" std="0.94 mm" min="9.66 mm"  max="20.92 mm" samples="50"/>
      <!-- Table 1 has no height column for the chicken: the prose's mean and std only. -->
      <size axis="height" mean="13.26 mm" std="0.82 mm" samples="50"/>
    </material>
    <material name="Peanut" density="748 kg/m3" moisture="25.23 %" shear_modulus="13.37 MPa" poisson="0.362">
      <size axis="length" mean="11.28 mm" std="1.63 mm" min="7.68 mm" max="15.26 mm" samples="50"/>
      <!-- Table 1's "height" 7.22 mm; the prose calls it width, 7.22 +- 1.36 mm. -->
      <size axis="height" mean="7.22 mm" std="1.36 mm" min="6.28 mm" max="9.42 mm" samples="50"/>
    </material>
    <material name="Scallion" density="1023 kg/m3" moisture="88.54 %" shear_modulus="7.88 MPa" poisson="0.36">
      <!-- The prose repeats the chicken's 17.32 +- 1.32 mm for every scallion axis (a copy error); the
           length's spread is Table 1's CV, 5.24 %. -->
      <size axis="length" mean="9.43 mm" cv="5.24 %" min="7.96 mm" max="16.49 mm" samples="50"/>
      <!-- Height: the mean only. Table 1's other cells for it cannot be right (min 9.86 mm above the
           mean, CV 9.24 equal to the mean). -->
      <size axis="height" mean="9.24 mm" samples="50"/>
    </material>
  </materials>
  <measurements>
    <!-- Static friction, inclined plane (3.2): the board is tilted slowly from level until the piece
         starts to slide; the angle is the mean of 20 trials. The tilt rate is not stated ("slowly"),
         so on PMMA it is left to the rig's default (1 deg/s, quasi-static). On a cluster board a
         piece takes 40-85 s of simulated tilting at that rate (10-50 s of wall time a run), and
         5 deg/s reads the same: peanut on a peanut board at mu 0.3, seeds 1-10, 37.56 +- 6.2 deg at
         1 deg/s and 37.07 +- 5.7 deg at 5 deg/s (per seed -5.8 .. +3.6 deg, mean -0.5), in a
         quarter of the time. lab mu = tan(angle) is derived, not stored.
         The cluster boards: the paper does not say how they were laid. Diced chicken and scallion
         lie on a face; the rigs lay every board flat, touching. ASSUMED for the peanut board
         (board_random_share="20 %" on each of its eight measurements): a fifth of its kernels
         askew, as ellipsoids glued side by side come out. On a flat peanut board the peanut's
         roll and its pile ask for rolling frictions that no single value meets (0.11 and below
         0.07); with a fifth askew one set meets the board's slide, roll and the pile within
         1.3 deg (docs/virtual-tests.md, repose).
         ASSUMED for the scallion board (board_pitch="0.82" on each of its nine measurements): the
         pieces pressed together. The rigs' pitch 1 is the pieces' volume-equivalent diameter,
         9.6 mm, about a scallion piece's width lying (9.2 x 9.4 mm): neighbours touch and their
         round sides leave grooves between them. At 0.82 (7.9 mm) they overlap by about 1.4 mm, as
         soft pieces glued side by side and pressed do, and the grooves are shallower. On the
         flat board the peanut-scallion rolling friction cannot give both ways of its roll: the
         scallion rolls the lab's 122.5 mm on the peanut board at 0.088 (200 rolls at 0 .. 0.3:
         138.4, 127.3, 121.9, 111.5, 102.7, 94.6, 87.4 mm; the paper's value is 0.083), where the
         peanut rolls 85.5 mm on the scallion board against 112.5 (at 0 it rolls 102, still
         short). At 0.088 the peanut rolls 85.5, 78.2, 71.7, 113.0, 108.5, 113.3 and 103.5 mm at
         pitch 1, 0.9, 0.87, 0.84, 0.82, 0.8 and 0.75 (200 rolls each, standard errors 3.5-4.9 mm,
         the calibrated deck of the first whole run without cohesion): with the grooves shallower,
         below about 0.85, it rolls the lab's distance. The board's other tests move by what their
         own coefficients recalibrate: at 0.82 on that deck the chicken's roll 87.5 -> 91.1 mm,
         the scallion's 114.8 -> 129.1, the rebounds 13.5 -> 14.2 (chicken), 8.26 -> 8.04
         (peanut) and 12.8 -> 16.2 mm (scallion), the slides by 1.1 deg at most.
         The second whole run, recalibrated on this board, does not bear that out: the peanut's drop
         on it asks more restitution (0.2512 -> 0.2735), the scallion's roll on the peanut board then
         asks 0.128, and the peanut rolls 102.5 mm here (-8.9 %); the chicken rolls 94.2 mm here
         against 88.5 (+6.5 %; its compromise read 91.8 on the touching board). Two of the fifteen
         board rolls and rebounds fail on either board (docs/kung-pao-results.md). -->
    <measurement kind="sliding" particle="Chicken" surface="PMMA" value="18.6 deg" trials="20" note="3.2.1, chicken on PMMA board">
      <setup start_angle="0 deg"/>
    </measurement>
    <measurement kind="sliding" particle="Chicken" surface="Chicken" value="51.0 deg" trials="20" note="3.2.2, chicken on chicken cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s"/>
    </measurement>
    <measurement kind="sliding" particle="Chicken" surface="Peanut" value="41.6 deg" trials="20" note="3.2.3, chicken on peanut cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_random_share="20 %"/>
    </measurement>
    <measurement kind="sliding" particle="Chicken" surface="Scallion" value="30.6 deg" trials="20" note="3.2.4, chicken on scallion cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_pitch="0.82"/>
    </measurement>
    <measurement kind="sliding" particle="Peanut" surface="PMMA" value="25.8 deg" trials="20" note="3.2.1, peanut on PMMA board">
      <setup start_angle="0 deg"/>
    </measurement>
    <measurement kind="sliding" particle="Peanut" surface="Chicken" value="34.0 deg" trials="20" note="3.2.2, peanut on chicken cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s"/>
    </measurement>
    <measurement kind="sliding" particle="Peanut" surface="Peanut" value="43.0 deg" trials="20" note="3.2.3, peanut on peanut cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_random_share="20 %"/>
    </measurement>
    <measurement kind="sliding" particle="Peanut" surface="Scallion" value="36.6 deg" trials="20" note="3.2.4, peanut on scallion cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_pitch="0.82"/>
    </measurement>
    <measurement kind="sliding" particle="Scallion" surface="PMMA" value="46.1 deg" trials="20" note="3.2.1, scallion on PMMA board">
      <setup start_angle="0 deg"/>
    </measurement>
    <measurement kind="sliding" particle="Scallion" surface="Chicken" value="38.8 deg" trials="20" note="3.2.2, scallion on chicken cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s"/>
    </measurement>
    <measurement kind="sliding" particle="Scallion" surface="Peanut" value="41.8 deg" trials="20" note="3.2.3, scallion on peanut cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_random_share="20 %"/>
    </measurement>
    <measurement kind="sliding" particle="Scallion" surface="Scallion" value="44.2 deg" trials="20" note="3.2.4, scallion on scallion cluster board">
      <setup start_angle="0 deg" tilt_rate="5 deg/s" board_pitch="0.82"/>
    </measurement>
    <!-- Rolling friction, ramp and flat board (3.3): released 200 mm up a 60 deg ramp, the distance
         rolled on the flat board is the mean of 20 trials. -->
    <measurement kind="rolling" particle="Chicken" surface="PMMA" value="135.3 mm" trials="20" note="3.3.1, chicken on PMMA board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Chicken" surface="Chicken" value="88.5 mm" trials="20" note="3.3.2, chicken on chicken cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Chicken" surface="Peanut" value="92 mm" trials="20" note="3.3.3, chicken on peanut cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_random_share="20 %"/>
    </measurement>
    <measurement kind="rolling" particle="Chicken" surface="Scallion" value="88.5 mm" trials="20" note="3.3.4, chicken on scallion cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_pitch="0.82"/>
    </measurement>
    <measurement kind="rolling" particle="Peanut" surface="PMMA" value="121.1 mm" trials="20" note="3.3.1, peanut on PMMA board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Peanut" surface="Chicken" value="98.5 mm" trials="20" note="3.3.2, peanut on chicken cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Peanut" surface="Peanut" value="94 mm" trials="20" note="3.3.3, peanut on peanut cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_random_share="20 %"/>
    </measurement>
    <measurement kind="rolling" particle="Peanut" surface="Scallion" value="112.5 mm" trials="20" note="3.3.4, peanut on scallion cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_pitch="0.82"/>
    </measurement>
    <measurement kind="rolling" particle="Scallion" surface="PMMA" value="104 mm" trials="20" note="3.3.1, scallion on PMMA board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Scallion" surface="Chicken" value="111.3 mm" trials="20" note="3.3.2, scallion on chicken cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
    <measurement kind="rolling" particle="Scallion" surface="Peanut" value="122.5 mm" trials="20" note="3.3.3, scallion on peanut cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_random_share="20 %"/>
    </measurement>
    <measurement kind="rolling" particle="Scallion" surface="Scallion" value="111.7 mm" trials="20" note="3.3.4, scallion on scallion cluster board">
      <setup ramp_angle="60 deg" release_distance="200 mm" board_pitch="0.82"/>
    </measurement>
    <!-- Restitution, drop test (3.4, Table 4): dropped from H = 300 mm, the highest rebound h is the
         mean of 20 trials; e = sqrt(h / H) is derived (derived_restitution()), not stored. The paper
         names the pairs "A-B" and does not say which was dropped on which for the cross pairs; we read
         "A-B" as A dropped on a B board, as in "Diced chicken-PMMA": chicken on a peanut board,
         chicken on a scallion board, peanut on a scallion board. -->
    <measurement kind="drop" particle="Chicken" surface="PMMA" value="50.5 mm" trials="20" note="Table 4, chicken on PMMA board">
      <setup drop_height="300 mm"/>
    </measurement>
    <measurement kind="drop" particle="Peanut" surface="PMMA" value="21.2 mm" trials="20" note="Table 4, peanut on PMMA board">
      <setup drop_height="300 mm"/>
    </measurement>
    <measurement kind="drop" particle="Scallion" surface="PMMA" value="5.1 mm" trials="20" note="Table 4, scallion on PMMA board">
      <setup drop_height="300 mm"/>
    </measurement>
    <measurement kind="drop" particle="Chicken" surface="Chicken" value="17.6 mm" trials="20" note="Table 4, chicken on chicken cluster board">
      <setup drop_height="300 mm"/>
    </measurement>
    <measurement kind="drop" particle="Chicken" surface="Peanut" value="20.7 mm" trials="20" note="Table 4, chicken on peanut cluster board">
      <setup drop_height="300 mm" board_random_share="20 %"/>
    </measurement>
    <measurement kind="drop" particle="Chicken" surface="Scallion" value="13.2 mm" trials="20" note="Table 4, chicken on scallion cluster board">
      <setup drop_height="300 mm" board_pitch="0.82"/>
    </measurement>
    <measurement kind="drop" particle="Peanut" surface="Peanut" value="34.8 mm" trials="20" note="Table 4, peanut on peanut cluster board">
      <setup drop_height="300 mm" board_random_share="20 %"/>
    </measurement>
    <measurement kind="drop" particle="Peanut" surface="Scallion" value="8.2 mm" trials="20" note="Table 4, peanut on scallion cluster board">
      <setup drop_height="300 mm" board_pitch="0.82"/>
    </measurement>
    <measurement kind="drop" particle="Scallion" surface="Scallion" value="13.2 mm" trials="20" note="Table 4, scallion on scallion cluster board">
      <setup drop_height="300 mm" board_pitch="0.82"/>
    </measurement>
    <!-- Angle of repose, funnel method on PMMA (4.1): a 304 stainless steel funnel filled with 250 g
         is lifted at 20 mm/s; the angle is the mean of 10 piles (both sides of each, line fits to the
         digitised contour). -->
    <!-- The mixture: the paper does not give its composition. ASSUMED: half chicken, a quarter each of
         peanut and scallion by mass, a typical Kung Pao chicken recipe (the chicken is the main
         ingredient); flagged assumed="true" so that a calibration can report it. -->
    <measurement kind="repose" surface="PMMA" funnel="Steel304" value="29.96 deg" trials="10" note="4.1, mixture">
      <blend assumed="true">
        <component type="Chicken" fraction="0.5"/>
        <component type="Peanut" fraction="0.25"/>
        <component type="Scallion" fraction="0.25"/>
      </blend>
      <setup mass="250 g" lift_speed="20 mm/s"/>
    </measurement>
    <measurement kind="repose" particle="Chicken" surface="PMMA" funnel="Steel304" value="32.99 deg" trials="10" note="4.1, chicken">
      <setup mass="250 g" lift_speed="20 mm/s"/>
    </measurement>
    <measurement kind="repose" particle="Peanut" surface="PMMA" funnel="Steel304" value="27.99 deg" trials="10" note="4.1, peanut">
      <setup mass="250 g" lift_speed="20 mm/s"/>
    </measurement>
    <measurement kind="repose" particle="Scallion" surface="PMMA" funnel="Steel304" value="35.89 deg" trials="10" note="4.1, scallion">
      <setup mass="250 g" lift_speed="20 mm/s"/>
    </measurement>
  </measurements>
</lab>

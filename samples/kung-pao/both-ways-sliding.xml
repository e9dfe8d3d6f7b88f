<?xml version="1.0" encoding="UTF-8"?>
<!-- Could one static friction per cross pair give both ways of its sliding test? The paper measured
     each bulk pair both ways (a chicken die on a peanut board, a peanut on a chicken board) and kept
     the way closer to the lab; the check of the calibrated deck then fails the ways not kept
     (docs/kung-pao-results.md). Here each pair's coefficient is weighed against both ways at once,
     each miss counted in the 1 deg the issue allows (a compromise, docs/campaign-format.md), on the
     calibrated deck and as its validation measures the boards (no rolling, no cohesion).

         demcal calibrate samples/kung-pao/both-ways-sliding.xml -o DIR

     3600 slides, 12 minutes on one core. Measured (main's engine, seeds 1-100 at each value; the
     scallion board then at pitch 1, before lab.xml pressed it to 0.82, which moves a slide on it
     by 1.1 deg at most):
       Chicken-Peanut   0.6785: chicken on peanut 40.49 (lab 41.6), peanut on chicken 35.09 (lab 34.0)
       Chicken-Scallion 0.5965: chicken on scallion 34.37 (lab 30.6), scallion on chicken 35.0 (lab 38.8)
       Peanut-Scallion  0.6666: peanut on scallion 39.4 (lab 36.6), scallion on peanut 39.0 (lab 41.8)
     The best compromise still misses each way by 1.1, 3.8 and 2.8 deg. The lab's two ways differ
     by 7.6, 8.2 and 5.2 deg; the model's, at one coefficient, by 5.4, 0.6 and -0.4 deg. One
     coefficient per pair, as in EDEM, cannot carry that difference between the ways. -->
<campaign format="demcal-campaign" version="1" name="both ways of the cross pairs' sliding">
  <deck href="calibrated-deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="100" seed="1"/>
  <stage name="sf-chicken-peanut-both" method="compromise" tolerance="1 deg">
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
    <parameter path="interaction:Chicken:Peanut:static_friction" values="0.55:0.80:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="Peanut"/>
    <measurement kind="sliding" particle="Peanut" surface="Chicken"/>
    <fit model="linear"/>
  </stage>
  <stage name="sf-chicken-scallion-both" method="compromise" tolerance="1 deg">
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
    <parameter path="interaction:Chicken:Scallion:static_friction" values="0.40:0.90:0.10"/>
    <measurement kind="sliding" particle="Chicken" surface="Scallion"/>
    <measurement kind="sliding" particle="Scallion" surface="Chicken"/>
    <fit model="linear"/>
  </stage>
  <stage name="sf-peanut-scallion-both" method="compromise" tolerance="1 deg">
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
    <parameter path="interaction:Peanut:Scallion:static_friction" values="0.45:0.95:0.10"/>
    <measurement kind="sliding" particle="Peanut" surface="Scallion"/>
    <measurement kind="sliding" particle="Scallion" surface="Peanut"/>
    <fit model="linear"/>
  </stage>
</campaign>

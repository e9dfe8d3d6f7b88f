<?xml version="1.0" encoding="UTF-8"?>
<!-- A campaign of every method on cheap tests (drops and slides of the Kung Pao sample), for the
     driver's tests: each stage starts from what the earlier ones found. -->
<campaign format="demcal-campaign" version="1" name="every method on drops">
  <deck href="../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../samples/kung-pao/lab.xml"/>
  <defaults repeats="2" seed="1"/>
  <preset name="quick" repeats="1" points="3" centre-points="2" solutions="2"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.2:0.5:0.1"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="linear" x="measurement"/>
  </stage>
  <stage name="e-solve" method="solve" tolerance="2 %" max-evaluations="10">
    <parameter path="interaction:Peanut:PMMA:restitution" min="0.2" max="0.8"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
  <stage name="path" method="steepest-ascent" steps="4" stop="all" response="relative-error">
    <factor path="interaction:Chicken:PMMA:restitution" start="0.4" step="0.1"/>
    <factor path="interaction:Chicken:PMMA:rolling_friction" start="0.02" step="0.02"/>
    <factor path="interaction:Chicken:Chicken:restitution" start="0.2" step="0.05"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="bbd" method="box-behnken" centre-points="3" model="quadratic" response="relative-error">
    <factor path="interaction:Chicken:PMMA:restitution" from="path"/>
    <factor path="interaction:Chicken:PMMA:rolling_friction" from="path"/>
    <factor path="interaction:Chicken:Chicken:restitution" from="path"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="best" method="optimize" surface="bbd" solutions="3" repeats="2"/>
  <stage name="check" method="validate" tolerance="10 %">
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

<?xml version="1.0" encoding="UTF-8"?>
<!-- a preset keeps a design whose three factors come from an ascent it skips: one message -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <preset name="design-only" stages="bbd"/>
  <stage name="asc" method="steepest-ascent" repeats="1" steps="3">
    <factor path="jkr:Chicken:Peanut:surface_energy" start="0.2 J/m2" step="0.2 J/m2"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" start="0.6 J/m2" step="0.3 J/m2"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" start="0.2 J/m2" step="0.4 J/m2"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion" surface="PMMA"/>
  </stage>
  <stage name="bbd" method="box-behnken" repeats="1">
    <factor path="jkr:Chicken:Peanut:surface_energy" from="asc"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" from="asc"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" from="asc"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion" surface="PMMA"/>
  </stage>
</campaign>

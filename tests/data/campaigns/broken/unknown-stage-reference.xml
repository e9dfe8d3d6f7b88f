<?xml version="1.0" encoding="UTF-8"?>
<!-- a design whose range comes from a stage that does not exist -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="ascent" method="steepest-ascent" steps="5">
    <factor path="jkr:Chicken:Peanut:surface_energy" start="0.2 J/m2" step="0.2 J/m2"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" start="0.6 J/m2" step="0.3 J/m2"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" start="0.2 J/m2" step="0.4 J/m2"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion"/>
  </stage>
  <stage name="bbd" method="box-behnken" repeats="1">
    <factor path="jkr:Chicken:Peanut:surface_energy" from="ascnet"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" from="ascent"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" from="ascent"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion"/>
  </stage>
</campaign>

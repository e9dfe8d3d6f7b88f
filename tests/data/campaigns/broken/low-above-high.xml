<?xml version="1.0" encoding="UTF-8"?>
<!-- a design range written the wrong way round -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="bbd" method="box-behnken">
    <factor path="jkr:Chicken:Peanut:surface_energy" low="0.8 J/m2" high="0.4 J/m2"/>
    <factor path="jkr:Chicken:Scallion:surface_energy" low="0.9 J/m2" high="1.5 J/m2"/>
    <factor path="jkr:Peanut:Scallion:surface_energy" low="0.6 J/m2" high="1.4 J/m2"/>
    <measurement kind="repose" blend="Chicken Peanut Scallion"/>
  </stage>
</campaign>

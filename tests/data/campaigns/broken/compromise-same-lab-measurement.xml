<?xml version="1.0" encoding="UTF-8"?>
<!-- written two ways, the two measurements select one lab measurement: the stage would weigh it against itself -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="rf-pp" method="compromise" tolerance="5 %">
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA" funnel="Steel304"/>
    <fit model="linear"/>
  </stage>
</campaign>

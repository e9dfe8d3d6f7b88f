<?xml version="1.0" encoding="UTF-8"?>
<!-- a compromise counts each test's miss in its tolerance: the pile has none -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="rf-pp" method="compromise">
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut" repeats="100" tolerance="5 %"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA"/>
    <fit model="linear"/>
  </stage>
</campaign>

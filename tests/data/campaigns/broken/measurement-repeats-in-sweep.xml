<?xml version="1.0" encoding="UTF-8"?>
<!-- a measurement's own repeats mean something only where tests of one stage differ in cost -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="rf-pp" method="sweep">
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut" repeats="100"/>
    <fit model="linear" x="parameter"/>
  </stage>
</campaign>

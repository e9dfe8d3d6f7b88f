<?xml version="1.0" encoding="UTF-8"?>
<!-- a compromise weighs two or more tests against each other; with one it is a sweep -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="rf-pp" method="compromise" tolerance="5 %">
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
    <fit model="linear"/>
  </stage>
</campaign>

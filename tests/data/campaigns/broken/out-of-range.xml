<?xml version="1.0" encoding="UTF-8"?>
<!-- restitution above 1 -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:restitution" values="0.5:1.5:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

<?xml version="1.0" encoding="UTF-8"?>
<!-- a <set> of the parameter the stage calibrates, its pair written the other way round -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <set path="interaction:PMMA:Chicken:static_friction" value="0.3"/>
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

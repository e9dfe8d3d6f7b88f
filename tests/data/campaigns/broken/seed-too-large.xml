<?xml version="1.0" encoding="UTF-8"?>
<!-- a seed beyond the largest one taken -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep" seed="4000000000">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

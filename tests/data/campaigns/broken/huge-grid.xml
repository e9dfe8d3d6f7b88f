<?xml version="1.0" encoding="UTF-8"?>
<!-- a grid of ten billion values -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0:1e10:1"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

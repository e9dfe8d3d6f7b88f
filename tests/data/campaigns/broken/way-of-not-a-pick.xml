<?xml version="1.0" encoding="UTF-8"?>
<!-- a solve on "the way kept" by a stage that keeps no way (a sweep, not a pick-closer) -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
  <stage name="sf-2" method="solve" way-of="sf">
    <parameter path="interaction:Chicken:PMMA:static_friction" min="0.1" max="0.5"/>
  </stage>
</campaign>

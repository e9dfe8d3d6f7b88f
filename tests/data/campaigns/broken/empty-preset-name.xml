<?xml version="1.0" encoding="UTF-8"?>
<!-- a preset no --preset can name -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <preset name="" repeats="1"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

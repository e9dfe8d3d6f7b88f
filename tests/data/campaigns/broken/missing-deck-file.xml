<?xml version="1.0" encoding="UTF-8"?>
<!-- a deck href to a file that is not there -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="no-such-deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
    <fit model="quadratic"/>
  </stage>
</campaign>

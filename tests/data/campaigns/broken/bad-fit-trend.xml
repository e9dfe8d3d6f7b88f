<?xml version="1.0" encoding="UTF-8"?>
<!-- a trend on the paper's way round (x = measurement): the monotone regression reads the response curve -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="jkr" method="sweep" repeats="3">
    <parameter path="jkr:Chicken:Chicken:surface_energy" values="0:2.0:0.2 J/m2"/>
    <measurement kind="repose" particle="Chicken" surface="PMMA"/>
    <fit model="linear" trend="rising"/>
  </stage>
</campaign>

<?xml version="1.0" encoding="UTF-8"?>
<!-- a pick-closer stage needs two alternatives -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf-cp" method="pick-closer">
    <parameter path="interaction:Chicken:Peanut:static_friction" values="0.3:1.1:0.1"/>
    <measurement kind="sliding" particle="Chicken" surface="Peanut"/>
  </stage>
</campaign>

<?xml version="1.0" encoding="UTF-8"?>
<!-- a sweep's grid on a solve's parameter: it would mean nothing there -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="e" method="solve" tolerance="5 mm">
    <parameter path="interaction:Chicken:PMMA:restitution" min="0.3" max="0.6"
               values="0.1:0.5:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

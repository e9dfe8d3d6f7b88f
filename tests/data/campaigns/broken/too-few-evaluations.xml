<?xml version="1.0" encoding="UTF-8"?>
<!-- a root search needs the two bounds and a point between -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="e" method="solve" tolerance="5 mm" max-evaluations="2">
    <parameter path="interaction:Chicken:PMMA:restitution" min="0.3" max="0.6"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

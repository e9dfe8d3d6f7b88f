<?xml version="1.0" encoding="UTF-8"?>
<!-- an unknown test kind: one message, not one more for the tolerance of a kind not known -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="e" method="solve" tolerance="5 mm">
    <parameter path="interaction:Chicken:PMMA:restitution" min="0.3" max="0.6"/>
    <measurement kind="bounce" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

<?xml version="1.0" encoding="UTF-8"?>
<!-- rolling has no closed form to compare with -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="rf-cp" method="pick-closer" rule="closed-form">
    <parameter path="interaction:Chicken:Peanut:rolling_friction" values="0.02:0.38:0.04"/>
    <measurement kind="rolling" particle="Chicken" surface="Peanut"/>
    <measurement kind="rolling" particle="Peanut" surface="Chicken"/>
  </stage>
</campaign>

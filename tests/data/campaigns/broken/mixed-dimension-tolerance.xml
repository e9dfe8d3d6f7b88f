<?xml version="1.0" encoding="UTF-8"?>
<!-- an absolute tolerance over a length and an angle -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="check" method="validate" tolerance="1 deg">
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>

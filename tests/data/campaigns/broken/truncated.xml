<?xml version="1.0" encoding="UTF-8"?>
<!-- a file cut short inside a stage (a copy that did not finish) -->
<campaign format="demcal-campaign" version="1" name="broken">
  <deck href="../../../../samples/kung-pao/deck.xml"/>
  <lab href="../../../../samples/kung-pao/lab.xml"/>
  <stage name="sf" method="sweep">
    <parameter path="interaction:Chicken:PMMA:static_friction" val

<?xml version="1.0" encoding="UTF-8"?>
<experiment format="demcal-experiment" version="1" name="repose">
  <deck file="deck.xml"/>
  <test kind="repose" surface="PMMA">
    <setup mass="200 g" lift_speed="20 mm/s" blend="Pea:0.7,Cracker:0.3" funnel_outlet_diameter="3 cm" settle_time="400 ms"/>
  </test>
  <recording file="repose.csv"/>
  <noise position="1 mm"/>
</experiment>

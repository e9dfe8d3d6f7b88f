<?xml version="1.0" encoding="UTF-8"?>
<!-- Made by demcal-recording-generator (tools/recording_generator); see ../README.md. -->
<experiment format="demcal-experiment" version="1" name="pile of sauced lentils on PMMA, 8 g from a 25 mm funnel">
  <deck file="../pile-deck.xml"/>
  <test kind="repose" particle="Lentil" surface="PMMA">
    <setup funnel_cone_height="30 mm" funnel_outlet_diameter="25 mm" funnel_top_diameter="60 mm" lift_speed="40 mm/s" mass="8 g" settle_time="0.3 s"/>
  </test>
  <recording file="recording.csv"/>
  <noise position="0.3 mm"/>
</experiment>

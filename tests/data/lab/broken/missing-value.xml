<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="missing value">
  <measurements>
    <measurement kind="rolling" particle="Peanut" surface="PMMA" trials="20">
      <setup ramp_angle="60 deg" release_distance="200 mm"/>
    </measurement>
  </measurements>
</lab>

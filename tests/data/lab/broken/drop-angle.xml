<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="a rebound height in degrees">
  <measurements>
    <measurement kind="drop" particle="Peanut" surface="Peanut" value="34.8 deg">
      <setup drop_height="300 mm"/>
    </measurement>
  </measurements>
</lab>

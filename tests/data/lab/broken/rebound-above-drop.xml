<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="a rebound higher than the drop">
  <measurements>
    <measurement kind="drop" particle="Chicken" surface="PMMA" value="350 mm">
      <setup drop_height="300 mm"/>
    </measurement>
  </measurements>
</lab>

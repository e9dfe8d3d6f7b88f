<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="a drop height on an inclined plane">
  <measurements>
    <measurement kind="sliding" particle="Scallion" surface="PMMA" value="46.1 deg">
      <setup start_angle="0 deg"
             drop_height="300 mm"/>
    </measurement>
  </measurements>
</lab>

<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="a pile of chicken that is also a mixture">
  <measurements>
    <measurement kind="repose" particle="Chicken" surface="PMMA" value="30 deg">
      <blend>
        <component type="Chicken" fraction="0.5"/>
        <component type="Peanut" fraction="0.5"/>
      </blend>
    </measurement>
  </measurements>
</lab>

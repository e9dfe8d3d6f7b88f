<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="fractions summing to 1.1">
  <measurements>
    <measurement kind="repose" surface="PMMA" value="29.96 deg">
      <blend>
        <component type="Chicken" fraction="0.5"/>
        <component type="Peanut" fraction="30 %"/>
        <component type="Scallion" fraction="0.3"/>
      </blend>
    </measurement>
  </measurements>
</lab>

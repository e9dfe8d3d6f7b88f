<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="unknown kind">
  <measurements>
    <measurement kind="sliding" particle="Chicken" surface="PMMA" value="18.6 deg"/>
    <measurement kind="bounce" particle="Chicken" surface="PMMA" value="50.5 mm"/>
  </measurements>
</lab>

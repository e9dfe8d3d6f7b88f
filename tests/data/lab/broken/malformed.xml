<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="malformed">
  <measurements>
    <measurement kind="sliding" particle="Chicken" surface="PMMA" value="18.6 deg">
  </measurements>
</lab>

<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="a sliding angle in mm">
  <measurements>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"
                 value="18.6 mm" trials="20"/>
  </measurements>
</lab>

<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="poisson 0.5">
  <materials>
    <material name="Chicken" poisson="0.5"/>
  </materials>
</lab>

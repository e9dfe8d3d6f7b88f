<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="two chickens">
  <materials>
    <material name="Chicken" density="1085 kg/m3"/>
    <material name="Chicken" density="1090 kg/m3"/>
  </materials>
</lab>

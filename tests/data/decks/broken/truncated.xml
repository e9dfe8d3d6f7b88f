<?xml version="1.0" encoding="UTF-8"?>
<!-- Truncated: the file ends in the middle of an <interaction> tag, the deck is never closed. -->
<deck format="demcal-deck" version="1" name="broken">
  <materials>
    <material name="Grain" type="bulk" poisson="0.3" shear_modulus="10 MPa" density="2600"/>
    <material name="Steel" type="equipment" poisson="0.3" shear_modulus="80 GPa" density="7850"/>
  </materials>
  <interactions>
    <interaction a="Grain" b="Grain" restitution="0.5" sta
<?xml version="1.0" encoding="UTF-8"?>
<!-- Malformed XML: <materials> is closed by </material> (mismatched end tag). -->
<deck format="demcal-deck" version="1" name="broken">
  <materials>
    <material name="Grain" poisson="0.3" shear_modulus="1 MPa" density="1000"/>
  </material>
</deck>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Wrong root element: <simulation-deck> instead of <deck>. -->
<simulation-deck format="demcal-deck" version="1">
</simulation-deck>

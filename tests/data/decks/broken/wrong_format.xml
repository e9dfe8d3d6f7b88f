<?xml version="1.0" encoding="UTF-8"?>
<!-- Wrong format: format="edem-deck" on the root, expected demcal-deck. -->
<deck format="edem-deck" version="1">
</deck>

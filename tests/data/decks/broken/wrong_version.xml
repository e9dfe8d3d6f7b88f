<?xml version="1.0" encoding="UTF-8"?>
<!-- Wrong version: version="2"; this reader reads version 1. -->
<deck format="demcal-deck" version="2">
</deck>

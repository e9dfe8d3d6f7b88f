<?xml version="1.0" encoding="UTF-8"?>
<!-- Binary junk: invalid UTF-8 (a lone 0xFF byte) on line 4. -->
<deck format="demcal-deck" version="1" name="broken">
  <materials ÿþ>
</deck>

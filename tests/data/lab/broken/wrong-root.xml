<?xml version="1.0" encoding="UTF-8"?>
<deck format="demcal-deck" version="1" name="a deck, not a lab file"/>

<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab"
     version="2" name="from the future"/>

<?xml version="1.0" encoding="UTF-8"?>
<lab format="demcal-lab" version="1" name="three problems, all reported">
  <measurements>
    <measurement kind="sliding" particle="Chicken" surface="PMMA" value="18.6 kg"/>
    <measurement kind="rolling" particle="Chicken" surface="PMMA" value="135.3 mm" trials="many"/>
    <measurement kind="drop" surface="PMMA" value="50.5 mm"/>
  </measurements>
</lab>

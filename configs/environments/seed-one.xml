<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed test environment one (thesis 5.1), reconstructed: 50 x 50, relatively open, one beacon
     in the centre that most of the world can see. A few scattered obstacles cast small shadows.
     The robot starts in the free lower-left corner (configs/seed-suite.xml). The thesis gives
     only "fifty units in width and height", "relatively open" and "a beacon entity located
     centrally"; the obstacles' shapes and sizes are ours, chosen once from that description and
     never adjusted to bring a result nearer the thesis's (docs/reproduction.md). -->
<environment width="50" height="50">
  <polygon beacon="true">
    <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
  </polygon>
  <polygon>
    <vertex x="8" y="30"/><vertex x="16" y="30"/><vertex x="16" y="34"/><vertex x="8" y="34"/>
  </polygon>
  <polygon>
    <vertex x="35" y="8"/><vertex x="44" y="8"/><vertex x="40" y="16"/>
  </polygon>
  <polygon>
    <vertex x="32" y="34"/><vertex x="42" y="34"/><vertex x="42" y="44"/><vertex x="39" y="44"/>
    <vertex x="39" y="37"/><vertex x="32" y="37"/>
  </polygon>
  <polygon>
    <vertex x="10" y="12"/><vertex x="11" y="12"/><vertex x="11" y="22"/><vertex x="10" y="22"/>
  </polygon>
  <polygon>
    <vertex x="20" y="42"/><vertex x="24" y="40"/><vertex x="26" y="44"/>
  </polygon>
</environment>

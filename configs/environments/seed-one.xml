<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed test environment one (thesis 5.1), reconstructed: 50 x 50, relatively open, one beacon
     in the centre that most of the world can see. A few scattered obstacles cast small shadows.
     The robot starts in the free lower-left corner (configs/seed-suite.xml). The triangle at the
     lower right is small (4 units): the 9-unit one of configs/example.xml hid the beacon from
     the whole lower-right corner, and 60 % of wall-following tests exited early there, against
     the thesis's 10 % in environment one. -->
<environment width="50" height="50">
  <polygon beacon="true">
    <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
  </polygon>
  <polygon>
    <vertex x="8" y="30"/><vertex x="16" y="30"/><vertex x="16" y="34"/><vertex x="8" y="34"/>
  </polygon>
  <polygon>
    <vertex x="37" y="10"/><vertex x="41" y="10"/><vertex x="39" y="14"/>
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

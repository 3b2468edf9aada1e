<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed test environment two (thesis 5.1), reconstructed: 50 x 50 like environment one but far
     more occluded. Long interior walls divide it into rooms joined by doorways 4 to 5 units
     wide; the beacon stands in the central hall, and the corner rooms (top left, top right,
     bottom right) have no line of sight to it. The robot starts in the bottom-left room. -->
<environment width="50" height="50">
  <polygon beacon="true">
    <vertex x="24" y="24"/><vertex x="27" y="24"/><vertex x="27" y="27"/><vertex x="24" y="27"/>
  </polygon>
  <!-- bottom-left room: a wall along y = 15 with a doorway at x 14..19 -->
  <polygon>
    <vertex x="0" y="15"/><vertex x="14" y="15"/><vertex x="14" y="16"/><vertex x="0" y="16"/>
  </polygon>
  <polygon>
    <vertex x="19" y="15"/><vertex x="22" y="15"/><vertex x="22" y="16"/><vertex x="19" y="16"/>
  </polygon>
  <!-- top-left room: an L of walls, doorway at the bottom-right corner -->
  <polygon>
    <vertex x="0" y="35"/><vertex x="12" y="35"/><vertex x="12" y="36"/><vertex x="0" y="36"/>
  </polygon>
  <polygon>
    <vertex x="16" y="35"/><vertex x="18" y="35"/><vertex x="18" y="50"/><vertex x="17" y="50"/>
    <vertex x="17" y="36"/><vertex x="16" y="36"/>
  </polygon>
  <!-- top-right room: walls along x = 34 and y = 36, doorway at x 38..43 -->
  <polygon>
    <vertex x="34" y="41"/><vertex x="35" y="41"/><vertex x="35" y="50"/><vertex x="34" y="50"/>
  </polygon>
  <polygon>
    <vertex x="34" y="36"/><vertex x="38" y="36"/><vertex x="38" y="37"/><vertex x="34" y="37"/>
  </polygon>
  <polygon>
    <vertex x="43" y="36"/><vertex x="50" y="36"/><vertex x="50" y="37"/><vertex x="43" y="37"/>
  </polygon>
  <!-- bottom-right room: a wall along x = 35 with a doorway at y 10..15, and a ceiling -->
  <polygon>
    <vertex x="35" y="0"/><vertex x="36" y="0"/><vertex x="36" y="10"/><vertex x="35" y="10"/>
  </polygon>
  <polygon>
    <vertex x="35" y="15"/><vertex x="36" y="15"/><vertex x="36" y="20"/><vertex x="35" y="20"/>
  </polygon>
  <polygon>
    <vertex x="36" y="19"/><vertex x="46" y="19"/><vertex x="46" y="20"/><vertex x="36" y="20"/>
  </polygon>
  <!-- screens in the central hall -->
  <polygon>
    <vertex x="20" y="20"/><vertex x="22" y="20"/><vertex x="22" y="31"/><vertex x="20" y="31"/>
  </polygon>
  <polygon>
    <vertex x="29" y="29"/><vertex x="31" y="29"/><vertex x="31" y="33"/><vertex x="25" y="33"/>
    <vertex x="25" y="31"/><vertex x="29" y="31"/>
  </polygon>
  <polygon>
    <vertex x="6" y="24"/><vertex x="12" y="24"/><vertex x="12" y="28"/><vertex x="6" y="28"/>
  </polygon>
  <polygon>
    <vertex x="26" y="6"/><vertex x="30" y="6"/><vertex x="28" y="11"/>
  </polygon>
</environment>

<?xml version="1.0" encoding="UTF-8"?>
<!-- A cluttered 50 x 50 world for property tests: concave obstacles with pockets, overlapping,
     nested and out-of-bounds ones, 0.05-unit slivers and a needle, and two beacons, with free
     corridors between them so a long random walk keeps moving. -->
<environment width="50" height="50">
  <!-- U-shaped pocket, open to +y -->
  <polygon>
    <vertex x="5" y="30"/><vertex x="15" y="30"/><vertex x="15" y="40"/><vertex x="13" y="40"/><vertex x="13" y="32"/><vertex x="7" y="32"/><vertex x="7" y="40"/><vertex x="5" y="40"/>
  </polygon>
  <!-- L-shaped corner -->
  <polygon>
    <vertex x="30" y="5"/><vertex x="40" y="5"/><vertex x="40" y="7"/><vertex x="32" y="7"/><vertex x="32" y="15"/><vertex x="30" y="15"/>
  </polygon>
  <!-- overlapping pair, first -->
  <polygon>
    <vertex x="18" y="9"/><vertex x="25" y="9"/><vertex x="25" y="13"/><vertex x="18" y="13"/>
  </polygon>
  <!-- overlapping pair, second -->
  <polygon>
    <vertex x="23" y="11"/><vertex x="27" y="11"/><vertex x="27" y="17"/><vertex x="23" y="17"/>
  </polygon>
  <!-- nested pair, outer -->
  <polygon>
    <vertex x="40" y="20"/><vertex x="46" y="20"/><vertex x="46" y="26"/><vertex x="40" y="26"/>
  </polygon>
  <!-- nested pair, inner -->
  <polygon>
    <vertex x="42" y="22"/><vertex x="44" y="22"/><vertex x="44" y="24"/><vertex x="42" y="24"/>
  </polygon>
  <!-- vertical sliver, 0.05 wide -->
  <polygon>
    <vertex x="18" y="28"/><vertex x="18.05" y="28"/><vertex x="18.05" y="38"/><vertex x="18" y="38"/>
  </polygon>
  <!-- horizontal sliver, 0.05 high -->
  <polygon>
    <vertex x="24" y="45"/><vertex x="34" y="45"/><vertex x="34" y="45.05"/><vertex x="24" y="45.05"/>
  </polygon>
  <!-- diagonal needle -->
  <polygon>
    <vertex x="28" y="26"/><vertex x="34" y="32"/><vertex x="33.95" y="32.05"/>
  </polygon>
  <!-- out of bounds at the top-left corner -->
  <polygon>
    <vertex x="-3" y="46"/><vertex x="3" y="46"/><vertex x="3" y="53"/><vertex x="-3" y="53"/>
  </polygon>
  <!-- out of bounds on the right -->
  <polygon>
    <vertex x="47" y="10"/><vertex x="53" y="10"/><vertex x="53" y="13"/><vertex x="47" y="13"/>
  </polygon>
  <!-- out of bounds at the bottom -->
  <polygon>
    <vertex x="20" y="-2"/><vertex x="26" y="-2"/><vertex x="23" y="3"/>
  </polygon>
  <!-- central beacon -->
  <polygon beacon="true">
    <vertex x="22" y="22"/><vertex x="25" y="22"/><vertex x="25" y="25"/><vertex x="22" y="25"/>
  </polygon>
  <!-- beacon in the top-right -->
  <polygon beacon="true">
    <vertex x="41" y="38"/><vertex x="45" y="38"/><vertex x="43" y="41"/>
  </polygon>
  <!-- notched arrow -->
  <polygon>
    <vertex x="9" y="5"/><vertex x="15" y="5"/><vertex x="12" y="8"/><vertex x="15" y="11"/><vertex x="9" y="11"/>
  </polygon>
  <!-- small square -->
  <polygon>
    <vertex x="4" y="16"/><vertex x="5" y="16"/><vertex x="5" y="17"/><vertex x="4" y="17"/>
  </polygon>
  <!-- small square -->
  <polygon>
    <vertex x="45" y="31"/><vertex x="46" y="31"/><vertex x="46" y="32"/><vertex x="45" y="32"/>
  </polygon>
  <!-- U-shaped pocket, open to -y -->
  <polygon>
    <vertex x="30" y="36"/><vertex x="32" y="36"/><vertex x="32" y="40"/><vertex x="36" y="40"/><vertex x="36" y="36"/><vertex x="38" y="36"/><vertex x="38" y="42"/><vertex x="30" y="42"/>
  </polygon>
  <!-- C-shaped hook -->
  <polygon>
    <vertex x="40" y="4"/><vertex x="46" y="4"/><vertex x="46" y="5"/><vertex x="41" y="5"/><vertex x="41" y="8"/><vertex x="46" y="8"/><vertex x="46" y="9"/><vertex x="40" y="9"/>
  </polygon>
</environment>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed test environment three (thesis 5.1), reconstructed: 70 x 70, roughly twice the area of
     the others, two beacons near the centre, and more places to get immobilised: U-shaped
     pockets, narrow gaps between obstacles about one robot wide, and wedge-shaped corners.
     The robot starts in the free lower-left corner. -->
<environment width="70" height="70">
  <polygon beacon="true">
    <vertex x="29" y="32"/><vertex x="32" y="32"/><vertex x="32" y="35"/><vertex x="29" y="35"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="38" y="35"/><vertex x="41" y="35"/><vertex x="41" y="38"/><vertex x="38" y="38"/>
  </polygon>
  <!-- U-shaped pockets, open towards the centre -->
  <polygon>
    <vertex x="8" y="50"/><vertex x="18" y="50"/><vertex x="18" y="60"/><vertex x="8" y="60"/>
    <vertex x="8" y="58"/><vertex x="16" y="58"/><vertex x="16" y="52"/><vertex x="8" y="52"/>
  </polygon>
  <polygon>
    <vertex x="50" y="8"/><vertex x="60" y="8"/><vertex x="60" y="10"/><vertex x="52" y="10"/>
    <vertex x="52" y="16"/><vertex x="60" y="16"/><vertex x="60" y="18"/><vertex x="50" y="18"/>
  </polygon>
  <polygon>
    <vertex x="48" y="50"/><vertex x="50" y="50"/><vertex x="50" y="58"/><vertex x="58" y="58"/>
    <vertex x="58" y="50"/><vertex x="60" y="50"/><vertex x="60" y="60"/><vertex x="48" y="60"/>
  </polygon>
  <!-- a row of pillars with gaps a little wider than the robot -->
  <polygon>
    <vertex x="20" y="20"/><vertex x="24" y="20"/><vertex x="24" y="24"/><vertex x="20" y="24"/>
  </polygon>
  <polygon>
    <vertex x="26.5" y="20"/><vertex x="30.5" y="20"/><vertex x="30.5" y="24"/><vertex x="26.5" y="24"/>
  </polygon>
  <polygon>
    <vertex x="33" y="20"/><vertex x="37" y="20"/><vertex x="37" y="24"/><vertex x="33" y="24"/>
  </polygon>
  <!-- wedges that make acute corners with the walls -->
  <polygon>
    <vertex x="0" y="30"/><vertex x="14" y="34"/><vertex x="0" y="36"/>
  </polygon>
  <polygon>
    <vertex x="70" y="40"/><vertex x="56" y="38"/><vertex x="70" y="33"/>
  </polygon>
  <polygon>
    <vertex x="30" y="70"/><vertex x="33" y="58"/><vertex x="36" y="70"/>
  </polygon>
  <!-- a narrow corridor between two long blocks -->
  <polygon>
    <vertex x="22" y="42"/><vertex x="40" y="42"/><vertex x="40" y="45"/><vertex x="22" y="45"/>
  </polygon>
  <polygon>
    <vertex x="22" y="47.5"/><vertex x="40" y="47.5"/><vertex x="40" y="50"/><vertex x="22" y="50"/>
  </polygon>
  <!-- scattered blocks -->
  <polygon>
    <vertex x="44" y="24"/><vertex x="50" y="26"/><vertex x="47" y="30"/>
  </polygon>
  <polygon>
    <vertex x="10" y="10"/><vertex x="14" y="10"/><vertex x="14" y="14"/><vertex x="10" y="14"/>
  </polygon>
  <polygon>
    <vertex x="24" y="4"/><vertex x="26" y="4"/><vertex x="26" y="14"/><vertex x="24" y="14"/>
  </polygon>
</environment>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py rooms 2 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 68 x 68, 22 rooms, 1 corridor, 22 doorways, 2 beacons. -->
<environment width="68" height="68" start="6.25 8.75 0">
  <polygon beacon="true">
    <vertex x="24.5" y="35.5"/><vertex x="27.5" y="35.5"/><vertex x="27.5" y="38.5"/><vertex x="24.5" y="38.5"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="26.5" y="23.5"/><vertex x="29.5" y="23.5"/><vertex x="29.5" y="26.5"/><vertex x="26.5" y="26.5"/>
  </polygon>
  <polygon><vertex x="12" y="0"/><vertex x="13" y="0"/><vertex x="13" y="8"/><vertex x="12" y="8"/></polygon>
  <polygon><vertex x="12" y="12"/><vertex x="13" y="12"/><vertex x="13" y="68"/><vertex x="12" y="68"/></polygon>
  <polygon><vertex x="0" y="17"/><vertex x="3.5" y="17"/><vertex x="3.5" y="18"/><vertex x="0" y="18"/></polygon>
  <polygon><vertex x="7.5" y="17"/><vertex x="13" y="17"/><vertex x="13" y="18"/><vertex x="7.5" y="18"/></polygon>
  <polygon><vertex x="0" y="23.5"/><vertex x="3.5" y="23.5"/><vertex x="3.5" y="24.5"/><vertex x="0" y="24.5"/></polygon>
  <polygon><vertex x="8.5" y="23.5"/><vertex x="13" y="23.5"/><vertex x="13" y="24.5"/><vertex x="8.5" y="24.5"/></polygon>
  <polygon><vertex x="0" y="47.5"/><vertex x="2" y="47.5"/><vertex x="2" y="48.5"/><vertex x="0" y="48.5"/></polygon>
  <polygon><vertex x="6.5" y="47.5"/><vertex x="13" y="47.5"/><vertex x="13" y="48.5"/><vertex x="6.5" y="48.5"/></polygon>
  <polygon><vertex x="0" y="38"/><vertex x="2.5" y="38"/><vertex x="2.5" y="39"/><vertex x="0" y="39"/></polygon>
  <polygon><vertex x="7.5" y="38"/><vertex x="13" y="38"/><vertex x="13" y="39"/><vertex x="7.5" y="39"/></polygon>
  <polygon><vertex x="12" y="30.5"/><vertex x="21.5" y="30.5"/><vertex x="21.5" y="31.5"/><vertex x="12" y="31.5"/></polygon>
  <polygon><vertex x="26.5" y="30.5"/><vertex x="68" y="30.5"/><vertex x="68" y="31.5"/><vertex x="26.5" y="31.5"/></polygon>
  <polygon><vertex x="44" y="0"/><vertex x="45" y="0"/><vertex x="45" y="7.5"/><vertex x="44" y="7.5"/></polygon>
  <polygon><vertex x="44" y="11.5"/><vertex x="45" y="11.5"/><vertex x="45" y="31.5"/><vertex x="44" y="31.5"/></polygon>
  <polygon><vertex x="33.5" y="0"/><vertex x="34.5" y="0"/><vertex x="34.5" y="20"/><vertex x="33.5" y="20"/></polygon>
  <polygon><vertex x="33.5" y="25"/><vertex x="34.5" y="25"/><vertex x="34.5" y="31.5"/><vertex x="33.5" y="31.5"/></polygon>
  <polygon><vertex x="12" y="17"/><vertex x="21" y="17"/><vertex x="21" y="18"/><vertex x="12" y="18"/></polygon>
  <polygon><vertex x="25.5" y="17"/><vertex x="34.5" y="17"/><vertex x="34.5" y="18"/><vertex x="25.5" y="18"/></polygon>
  <polygon><vertex x="33.5" y="13"/><vertex x="35.5" y="13"/><vertex x="35.5" y="14"/><vertex x="33.5" y="14"/></polygon>
  <polygon><vertex x="40" y="13"/><vertex x="45" y="13"/><vertex x="45" y="14"/><vertex x="40" y="14"/></polygon>
  <polygon><vertex x="44" y="15"/><vertex x="49" y="15"/><vertex x="49" y="16"/><vertex x="44" y="16"/></polygon>
  <polygon><vertex x="53.5" y="15"/><vertex x="68" y="15"/><vertex x="68" y="16"/><vertex x="53.5" y="16"/></polygon>
  <polygon><vertex x="58" y="0"/><vertex x="59" y="0"/><vertex x="59" y="4.5"/><vertex x="58" y="4.5"/></polygon>
  <polygon><vertex x="58" y="8.5"/><vertex x="59" y="8.5"/><vertex x="59" y="16"/><vertex x="58" y="16"/></polygon>
  <polygon><vertex x="56" y="15"/><vertex x="57" y="15"/><vertex x="57" y="22"/><vertex x="56" y="22"/></polygon>
  <polygon><vertex x="56" y="26.5"/><vertex x="57" y="26.5"/><vertex x="57" y="31.5"/><vertex x="56" y="31.5"/></polygon>
  <polygon><vertex x="42.5" y="30.5"/><vertex x="43.5" y="30.5"/><vertex x="43.5" y="53.5"/><vertex x="42.5" y="53.5"/></polygon>
  <polygon><vertex x="42.5" y="58.5"/><vertex x="43.5" y="58.5"/><vertex x="43.5" y="68"/><vertex x="42.5" y="68"/></polygon>
  <polygon><vertex x="12" y="50"/><vertex x="15.5" y="50"/><vertex x="15.5" y="51"/><vertex x="12" y="51"/></polygon>
  <polygon><vertex x="20" y="50"/><vertex x="43.5" y="50"/><vertex x="43.5" y="51"/><vertex x="20" y="51"/></polygon>
  <polygon><vertex x="31.5" y="30.5"/><vertex x="32.5" y="30.5"/><vertex x="32.5" y="38.5"/><vertex x="31.5" y="38.5"/></polygon>
  <polygon><vertex x="31.5" y="42.5"/><vertex x="32.5" y="42.5"/><vertex x="32.5" y="51"/><vertex x="31.5" y="51"/></polygon>
  <polygon><vertex x="27" y="50"/><vertex x="28" y="50"/><vertex x="28" y="60"/><vertex x="27" y="60"/></polygon>
  <polygon><vertex x="27" y="64.5"/><vertex x="28" y="64.5"/><vertex x="28" y="68"/><vertex x="27" y="68"/></polygon>
  <polygon><vertex x="42.5" y="51"/><vertex x="57" y="51"/><vertex x="57" y="52"/><vertex x="42.5" y="52"/></polygon>
  <polygon><vertex x="61.5" y="51"/><vertex x="68" y="51"/><vertex x="68" y="52"/><vertex x="61.5" y="52"/></polygon>
  <polygon><vertex x="53.5" y="30.5"/><vertex x="54.5" y="30.5"/><vertex x="54.5" y="41"/><vertex x="53.5" y="41"/></polygon>
  <polygon><vertex x="53.5" y="46"/><vertex x="54.5" y="46"/><vertex x="54.5" y="52"/><vertex x="53.5" y="52"/></polygon>
  <polygon><vertex x="42.5" y="38.5"/><vertex x="47.5" y="38.5"/><vertex x="47.5" y="39.5"/><vertex x="42.5" y="39.5"/></polygon>
  <polygon><vertex x="52" y="38.5"/><vertex x="54.5" y="38.5"/><vertex x="54.5" y="39.5"/><vertex x="52" y="39.5"/></polygon>
  <polygon><vertex x="53.5" y="38.5"/><vertex x="56" y="38.5"/><vertex x="56" y="39.5"/><vertex x="53.5" y="39.5"/></polygon>
  <polygon><vertex x="61" y="38.5"/><vertex x="68" y="38.5"/><vertex x="68" y="39.5"/><vertex x="61" y="39.5"/></polygon>
  <polygon><vertex x="51" y="51"/><vertex x="52" y="51"/><vertex x="52" y="60"/><vertex x="51" y="60"/></polygon>
  <polygon><vertex x="51" y="64.5"/><vertex x="52" y="64.5"/><vertex x="52" y="68"/><vertex x="51" y="68"/></polygon>
</environment>

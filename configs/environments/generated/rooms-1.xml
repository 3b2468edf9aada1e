<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py rooms 1 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 52 x 52, 9 rooms, 2 corridors, 14 doorways, 1 beacon. -->
<environment width="52" height="52" start="9.75 8.75 0">
  <polygon beacon="true">
    <vertex x="21" y="28"/><vertex x="24" y="28"/><vertex x="24" y="31"/><vertex x="21" y="31"/>
  </polygon>
  <polygon><vertex x="28" y="0"/><vertex x="29" y="0"/><vertex x="29" y="3"/><vertex x="28" y="3"/></polygon>
  <polygon><vertex x="28" y="8"/><vertex x="29" y="8"/><vertex x="29" y="28.5"/><vertex x="28" y="28.5"/></polygon>
  <polygon><vertex x="28" y="33"/><vertex x="29" y="33"/><vertex x="29" y="36.5"/><vertex x="28" y="36.5"/></polygon>
  <polygon><vertex x="28" y="41"/><vertex x="29" y="41"/><vertex x="29" y="52"/><vertex x="28" y="52"/></polygon>
  <polygon><vertex x="34.5" y="0"/><vertex x="35.5" y="0"/><vertex x="35.5" y="7"/><vertex x="34.5" y="7"/></polygon>
  <polygon><vertex x="34.5" y="11.5"/><vertex x="35.5" y="11.5"/><vertex x="35.5" y="20.5"/><vertex x="34.5" y="20.5"/></polygon>
  <polygon><vertex x="34.5" y="25"/><vertex x="35.5" y="25"/><vertex x="35.5" y="45.5"/><vertex x="34.5" y="45.5"/></polygon>
  <polygon><vertex x="34.5" y="49.5"/><vertex x="35.5" y="49.5"/><vertex x="35.5" y="52"/><vertex x="34.5" y="52"/></polygon>
  <polygon><vertex x="0" y="17"/><vertex x="5" y="17"/><vertex x="5" y="18"/><vertex x="0" y="18"/></polygon>
  <polygon><vertex x="9.5" y="17"/><vertex x="29" y="17"/><vertex x="29" y="18"/><vertex x="9.5" y="18"/></polygon>
  <polygon><vertex x="0" y="23"/><vertex x="5.5" y="23"/><vertex x="5.5" y="24"/><vertex x="0" y="24"/></polygon>
  <polygon><vertex x="10.5" y="23"/><vertex x="29" y="23"/><vertex x="29" y="24"/><vertex x="10.5" y="24"/></polygon>
  <polygon><vertex x="19" y="0"/><vertex x="20" y="0"/><vertex x="20" y="6.5"/><vertex x="19" y="6.5"/></polygon>
  <polygon><vertex x="19" y="11"/><vertex x="20" y="11"/><vertex x="20" y="18"/><vertex x="19" y="18"/></polygon>
  <polygon><vertex x="12.5" y="23"/><vertex x="13.5" y="23"/><vertex x="13.5" y="45"/><vertex x="12.5" y="45"/></polygon>
  <polygon><vertex x="12.5" y="50"/><vertex x="13.5" y="50"/><vertex x="13.5" y="52"/><vertex x="12.5" y="52"/></polygon>
  <polygon><vertex x="0" y="31.5"/><vertex x="3" y="31.5"/><vertex x="3" y="32.5"/><vertex x="0" y="32.5"/></polygon>
  <polygon><vertex x="7" y="31.5"/><vertex x="13.5" y="31.5"/><vertex x="13.5" y="32.5"/><vertex x="7" y="32.5"/></polygon>
  <polygon><vertex x="0" y="39.5"/><vertex x="6" y="39.5"/><vertex x="6" y="40.5"/><vertex x="0" y="40.5"/></polygon>
  <polygon><vertex x="10.5" y="39.5"/><vertex x="13.5" y="39.5"/><vertex x="13.5" y="40.5"/><vertex x="10.5" y="40.5"/></polygon>
  <polygon><vertex x="34.5" y="32"/><vertex x="42.5" y="32"/><vertex x="42.5" y="33"/><vertex x="34.5" y="33"/></polygon>
  <polygon><vertex x="47.5" y="32"/><vertex x="52" y="32"/><vertex x="52" y="33"/><vertex x="47.5" y="33"/></polygon>
  <polygon><vertex x="34.5" y="17.5"/><vertex x="41" y="17.5"/><vertex x="41" y="18.5"/><vertex x="34.5" y="18.5"/></polygon>
  <polygon><vertex x="45.5" y="17.5"/><vertex x="52" y="17.5"/><vertex x="52" y="18.5"/><vertex x="45.5" y="18.5"/></polygon>
</environment>

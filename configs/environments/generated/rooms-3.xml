<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py rooms 3 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 60 x 60, 18 rooms, 1 corridor, 24 doorways, 1 beacon. -->
<environment width="60" height="60" start="6.75 6.5 0">
  <polygon beacon="true">
    <vertex x="31" y="28"/><vertex x="34" y="28"/><vertex x="34" y="31"/><vertex x="31" y="31"/>
  </polygon>
  <polygon><vertex x="42.5" y="0"/><vertex x="43.5" y="0"/><vertex x="43.5" y="5"/><vertex x="42.5" y="5"/></polygon>
  <polygon><vertex x="42.5" y="9.5"/><vertex x="43.5" y="9.5"/><vertex x="43.5" y="19"/><vertex x="42.5" y="19"/></polygon>
  <polygon><vertex x="42.5" y="24"/><vertex x="43.5" y="24"/><vertex x="43.5" y="32.5"/><vertex x="42.5" y="32.5"/></polygon>
  <polygon><vertex x="42.5" y="37"/><vertex x="43.5" y="37"/><vertex x="43.5" y="49.5"/><vertex x="42.5" y="49.5"/></polygon>
  <polygon><vertex x="42.5" y="53.5"/><vertex x="43.5" y="53.5"/><vertex x="43.5" y="60"/><vertex x="42.5" y="60"/></polygon>
  <polygon><vertex x="48" y="0"/><vertex x="49" y="0"/><vertex x="49" y="6.5"/><vertex x="48" y="6.5"/></polygon>
  <polygon><vertex x="48" y="11.5"/><vertex x="49" y="11.5"/><vertex x="49" y="22"/><vertex x="48" y="22"/></polygon>
  <polygon><vertex x="48" y="27"/><vertex x="49" y="27"/><vertex x="49" y="38.5"/><vertex x="48" y="38.5"/></polygon>
  <polygon><vertex x="48" y="42.5"/><vertex x="49" y="42.5"/><vertex x="49" y="47"/><vertex x="48" y="47"/></polygon>
  <polygon><vertex x="48" y="52"/><vertex x="49" y="52"/><vertex x="49" y="60"/><vertex x="48" y="60"/></polygon>
  <polygon><vertex x="0" y="12.5"/><vertex x="19.5" y="12.5"/><vertex x="19.5" y="13.5"/><vertex x="0" y="13.5"/></polygon>
  <polygon><vertex x="24" y="12.5"/><vertex x="43.5" y="12.5"/><vertex x="43.5" y="13.5"/><vertex x="24" y="13.5"/></polygon>
  <polygon><vertex x="27.5" y="0"/><vertex x="28.5" y="0"/><vertex x="28.5" y="3"/><vertex x="27.5" y="3"/></polygon>
  <polygon><vertex x="27.5" y="7.5"/><vertex x="28.5" y="7.5"/><vertex x="28.5" y="13.5"/><vertex x="27.5" y="13.5"/></polygon>
  <polygon><vertex x="13" y="0"/><vertex x="14" y="0"/><vertex x="14" y="4"/><vertex x="13" y="4"/></polygon>
  <polygon><vertex x="13" y="8.5"/><vertex x="14" y="8.5"/><vertex x="14" y="13.5"/><vertex x="13" y="13.5"/></polygon>
  <polygon><vertex x="0" y="47"/><vertex x="33" y="47"/><vertex x="33" y="48"/><vertex x="0" y="48"/></polygon>
  <polygon><vertex x="37.5" y="47"/><vertex x="43.5" y="47"/><vertex x="43.5" y="48"/><vertex x="37.5" y="48"/></polygon>
  <polygon><vertex x="13.5" y="12.5"/><vertex x="14.5" y="12.5"/><vertex x="14.5" y="32"/><vertex x="13.5" y="32"/></polygon>
  <polygon><vertex x="13.5" y="36.5"/><vertex x="14.5" y="36.5"/><vertex x="14.5" y="48"/><vertex x="13.5" y="48"/></polygon>
  <polygon><vertex x="0" y="23.5"/><vertex x="6" y="23.5"/><vertex x="6" y="24.5"/><vertex x="0" y="24.5"/></polygon>
  <polygon><vertex x="10.5" y="23.5"/><vertex x="14.5" y="23.5"/><vertex x="14.5" y="24.5"/><vertex x="10.5" y="24.5"/></polygon>
  <polygon><vertex x="0" y="38.5"/><vertex x="5.5" y="38.5"/><vertex x="5.5" y="39.5"/><vertex x="0" y="39.5"/></polygon>
  <polygon><vertex x="10" y="38.5"/><vertex x="14.5" y="38.5"/><vertex x="14.5" y="39.5"/><vertex x="10" y="39.5"/></polygon>
  <polygon><vertex x="13.5" y="39"/><vertex x="30.5" y="39"/><vertex x="30.5" y="40"/><vertex x="13.5" y="40"/></polygon>
  <polygon><vertex x="35.5" y="39"/><vertex x="43.5" y="39"/><vertex x="43.5" y="40"/><vertex x="35.5" y="40"/></polygon>
  <polygon><vertex x="26.5" y="12.5"/><vertex x="27.5" y="12.5"/><vertex x="27.5" y="27"/><vertex x="26.5" y="27"/></polygon>
  <polygon><vertex x="26.5" y="31"/><vertex x="27.5" y="31"/><vertex x="27.5" y="40"/><vertex x="26.5" y="40"/></polygon>
  <polygon><vertex x="13.5" y="21"/><vertex x="18.5" y="21"/><vertex x="18.5" y="22"/><vertex x="13.5" y="22"/></polygon>
  <polygon><vertex x="23" y="21"/><vertex x="27.5" y="21"/><vertex x="27.5" y="22"/><vertex x="23" y="22"/></polygon>
  <polygon><vertex x="26" y="39"/><vertex x="27" y="39"/><vertex x="27" y="41"/><vertex x="26" y="41"/></polygon>
  <polygon><vertex x="26" y="45"/><vertex x="27" y="45"/><vertex x="27" y="48"/><vertex x="26" y="48"/></polygon>
  <polygon><vertex x="14.5" y="47"/><vertex x="15.5" y="47"/><vertex x="15.5" y="50.5"/><vertex x="14.5" y="50.5"/></polygon>
  <polygon><vertex x="14.5" y="55"/><vertex x="15.5" y="55"/><vertex x="15.5" y="60"/><vertex x="14.5" y="60"/></polygon>
  <polygon><vertex x="27.5" y="47"/><vertex x="28.5" y="47"/><vertex x="28.5" y="50"/><vertex x="27.5" y="50"/></polygon>
  <polygon><vertex x="27.5" y="54.5"/><vertex x="28.5" y="54.5"/><vertex x="28.5" y="60"/><vertex x="27.5" y="60"/></polygon>
  <polygon><vertex x="48" y="19"/><vertex x="53.5" y="19"/><vertex x="53.5" y="20"/><vertex x="48" y="20"/></polygon>
  <polygon><vertex x="58" y="19"/><vertex x="60" y="19"/><vertex x="60" y="20"/><vertex x="58" y="20"/></polygon>
  <polygon><vertex x="48" y="30.5"/><vertex x="51.5" y="30.5"/><vertex x="51.5" y="31.5"/><vertex x="48" y="31.5"/></polygon>
  <polygon><vertex x="56.5" y="30.5"/><vertex x="60" y="30.5"/><vertex x="60" y="31.5"/><vertex x="56.5" y="31.5"/></polygon>
  <polygon><vertex x="48" y="44"/><vertex x="50.5" y="44"/><vertex x="50.5" y="45"/><vertex x="48" y="45"/></polygon>
  <polygon><vertex x="55" y="44"/><vertex x="60" y="44"/><vertex x="60" y="45"/><vertex x="55" y="45"/></polygon>
</environment>

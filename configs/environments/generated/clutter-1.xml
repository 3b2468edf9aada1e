<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py clutter 1 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 52 x 52, 27 obstacles of 27 wanted, 1 beacon. -->
<environment width="52" height="52" start="5 5 0">
  <polygon beacon="true">
    <vertex x="24.5" y="24.5"/><vertex x="27.5" y="24.5"/><vertex x="27.5" y="27.5"/><vertex x="24.5" y="27.5"/>
  </polygon>
  <polygon><vertex x="16.43" y="43.22"/><vertex x="14.84" y="40.04"/><vertex x="16.3" y="38.25"/><vertex x="17.33" y="38.16"/><vertex x="19.12" y="41.68"/><vertex x="17.24" y="43.32"/></polygon>
  <polygon><vertex x="15.89" y="12.57"/><vertex x="15.91" y="11.83"/><vertex x="16.53" y="10.84"/><vertex x="17.72" y="12.35"/><vertex x="17.76" y="13.19"/><vertex x="17.67" y="13.68"/><vertex x="17.4" y="14.19"/></polygon>
  <polygon><vertex x="39.93" y="13"/><vertex x="39.92" y="12.98"/><vertex x="39.73" y="11.62"/><vertex x="40.12" y="10.73"/><vertex x="41.63" y="10.07"/><vertex x="43.68" y="12.14"/></polygon>
  <polygon><vertex x="10.96" y="32.01"/><vertex x="10.42" y="31.47"/><vertex x="10.25" y="31.16"/><vertex x="10.28" y="29.61"/><vertex x="10.63" y="29.16"/><vertex x="12.91" y="29.54"/><vertex x="12.94" y="29.6"/><vertex x="13.3" y="30.6"/></polygon>
  <polygon><vertex x="29.15" y="9.17"/><vertex x="29.16" y="9.14"/><vertex x="29.75" y="7.91"/><vertex x="31.69" y="6.31"/><vertex x="31.12" y="11.79"/><vertex x="30.48" y="11.9"/></polygon>
  <polygon><vertex x="32.76" y="21.73"/><vertex x="36.73" y="20.2"/><vertex x="36.02" y="22.98"/><vertex x="35.91" y="23.01"/></polygon>
  <polygon><vertex x="42.58" y="40.98"/><vertex x="43.63" y="39.79"/><vertex x="43.64" y="39.78"/><vertex x="44.81" y="39.4"/><vertex x="44.99" y="39.39"/><vertex x="46.62" y="40.55"/><vertex x="46.6" y="41.14"/><vertex x="45.78" y="42.37"/></polygon>
  <polygon><vertex x="44.46" y="46.74"/><vertex x="46.1" y="46.23"/><vertex x="47.08" y="46.63"/><vertex x="47.44" y="47.07"/><vertex x="46.23" y="48.82"/><vertex x="46.08" y="48.85"/><vertex x="44.66" y="48.52"/><vertex x="44.12" y="47.74"/></polygon>
  <polygon><vertex x="17.93" y="7.73"/><vertex x="18.26" y="7.04"/><vertex x="18.44" y="6.91"/><vertex x="19.03" y="6.71"/><vertex x="19.94" y="7.58"/><vertex x="18.98" y="8.57"/><vertex x="18.95" y="8.57"/><vertex x="18.45" y="8.52"/></polygon>
  <polygon><vertex x="15.75" y="23.67"/><vertex x="13.9" y="23.87"/><vertex x="11.68" y="22.05"/><vertex x="11.46" y="20.42"/><vertex x="15.33" y="19.15"/></polygon>
  <polygon><vertex x="32.1" y="45.2"/><vertex x="32.41" y="44.75"/><vertex x="33.89" y="44.67"/><vertex x="34.37" y="44.96"/><vertex x="34.77" y="45.47"/><vertex x="34.81" y="45.59"/></polygon>
  <polygon><vertex x="45.21" y="26.48"/><vertex x="45.13" y="26.47"/><vertex x="44.14" y="26.23"/><vertex x="41.92" y="22.97"/><vertex x="42.23" y="22.62"/><vertex x="43.77" y="22.27"/><vertex x="46.79" y="24"/><vertex x="46.98" y="24.33"/></polygon>
  <polygon><vertex x="24.69" y="43.89"/><vertex x="24.2" y="43.59"/><vertex x="24.04" y="43.38"/><vertex x="25.36" y="42.05"/><vertex x="25.41" y="42.08"/><vertex x="25.78" y="42.56"/><vertex x="25.74" y="43.49"/><vertex x="25.54" y="43.72"/></polygon>
  <polygon><vertex x="31.12" y="35.74"/><vertex x="31.17" y="35.52"/><vertex x="31.28" y="35.22"/><vertex x="32.47" y="34.44"/><vertex x="32.78" y="35"/><vertex x="32.44" y="36.3"/><vertex x="31.61" y="36.85"/></polygon>
  <polygon><vertex x="29.03" y="19.48"/><vertex x="25.69" y="16.92"/><vertex x="25.75" y="16.32"/><vertex x="26.34" y="15.42"/><vertex x="26.36" y="15.4"/><vertex x="26.91" y="15.11"/><vertex x="29.86" y="15.91"/><vertex x="30.57" y="18.33"/></polygon>
  <polygon><vertex x="6.55" y="40.73"/><vertex x="7.74" y="36.11"/><vertex x="9.02" y="38.01"/><vertex x="7.88" y="40.5"/><vertex x="6.81" y="40.79"/></polygon>
  <polygon><vertex x="21.99" y="21.85"/><vertex x="21.63" y="21.9"/><vertex x="21.35" y="21.86"/><vertex x="20.65" y="21.43"/><vertex x="20.89" y="19.37"/></polygon>
  <polygon><vertex x="48.17" y="17.95"/><vertex x="47.19" y="18.05"/><vertex x="47.27" y="15.18"/><vertex x="47.77" y="15.21"/><vertex x="48.29" y="15.41"/></polygon>
  <polygon><vertex x="38.04" y="4.18"/><vertex x="38.27" y="4.3"/><vertex x="38.45" y="4.46"/><vertex x="38.21" y="5.58"/></polygon>
  <polygon><vertex x="10.33" y="13.58"/><vertex x="10.23" y="13.5"/><vertex x="9.93" y="11.5"/><vertex x="10.3" y="11.09"/><vertex x="10.58" y="10.98"/><vertex x="10.85" y="10.97"/><vertex x="10.98" y="11"/><vertex x="11.74" y="12.97"/></polygon>
  <polygon><vertex x="19.52" y="31.95"/><vertex x="19.97" y="30.44"/><vertex x="20.67" y="30"/><vertex x="20.98" y="29.95"/><vertex x="22.31" y="31.65"/><vertex x="21.66" y="32.76"/><vertex x="21.63" y="32.78"/><vertex x="20.96" y="33.06"/></polygon>
  <polygon><vertex x="23.86" y="11.08"/><vertex x="23.7" y="10.58"/><vertex x="24.67" y="9.24"/><vertex x="24.68" y="9.24"/><vertex x="25.21" y="9.38"/><vertex x="24.77" y="11.53"/></polygon>
  <polygon><vertex x="4.39" y="23.22"/><vertex x="6.55" y="21.4"/><vertex x="6.86" y="21.49"/><vertex x="8.65" y="23.85"/><vertex x="8.6" y="24.79"/></polygon>
  <polygon><vertex x="44.31" y="34.12"/><vertex x="44.35" y="33.7"/><vertex x="44.43" y="33.45"/><vertex x="46.47" y="34.89"/></polygon>
  <polygon><vertex x="17.42" y="47.55"/><vertex x="18" y="46.98"/><vertex x="18.01" y="46.98"/><vertex x="19.55" y="47.04"/><vertex x="19.4" y="48.21"/><vertex x="17.4" y="47.81"/></polygon>
  <polygon><vertex x="24.3" y="4.84"/><vertex x="23.47" y="4.37"/><vertex x="23.27" y="4.03"/><vertex x="24.19" y="3.12"/><vertex x="24.63" y="3.71"/><vertex x="24.71" y="4.46"/><vertex x="24.64" y="4.62"/></polygon>
  <polygon><vertex x="44.02" y="4.18"/><vertex x="44.3" y="4.16"/><vertex x="44.79" y="4.27"/><vertex x="44.98" y="5.29"/><vertex x="44.49" y="5.58"/><vertex x="43.68" y="5.58"/></polygon>
</environment>

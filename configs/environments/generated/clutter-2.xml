<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py clutter 2 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 61 x 61, 37 obstacles of 37 wanted, 2 beacons. -->
<environment width="61" height="61" start="5 5 0">
  <polygon beacon="true">
    <vertex x="24.5" y="27.5"/><vertex x="27.5" y="27.5"/><vertex x="27.5" y="30.5"/><vertex x="24.5" y="30.5"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="33.5" y="30.5"/><vertex x="36.5" y="30.5"/><vertex x="36.5" y="33.5"/><vertex x="33.5" y="33.5"/>
  </polygon>
  <polygon><vertex x="49.51" y="54.75"/><vertex x="49.47" y="54.41"/><vertex x="50.15" y="52.89"/><vertex x="51.15" y="52.2"/><vertex x="53.09" y="53.11"/><vertex x="50.9" y="55.61"/><vertex x="49.84" y="55.33"/></polygon>
  <polygon><vertex x="14.05" y="8.9"/><vertex x="13.59" y="8.76"/><vertex x="12.45" y="7.36"/><vertex x="13.12" y="4.31"/><vertex x="15.17" y="3.94"/><vertex x="15.33" y="4.04"/><vertex x="15.43" y="4.11"/><vertex x="15.05" y="8.71"/></polygon>
  <polygon><vertex x="8.64" y="23.31"/><vertex x="10.22" y="23.73"/><vertex x="10.53" y="24.01"/><vertex x="9.71" y="27.71"/><vertex x="8.16" y="27.82"/></polygon>
  <polygon><vertex x="30.13" y="44.82"/><vertex x="30.02" y="44.44"/><vertex x="30.15" y="43.45"/><vertex x="31.8" y="42.2"/><vertex x="32.56" y="42.86"/><vertex x="32.61" y="43.73"/><vertex x="32.59" y="43.81"/></polygon>
  <polygon><vertex x="4.81" y="38.59"/><vertex x="5.85" y="37.15"/><vertex x="7.04" y="37.19"/><vertex x="7.25" y="37.47"/><vertex x="7.27" y="37.5"/><vertex x="7.07" y="38.4"/><vertex x="6.15" y="39.1"/><vertex x="5.67" y="39.19"/></polygon>
  <polygon><vertex x="53.29" y="37.61"/><vertex x="51.03" y="37.02"/><vertex x="50.65" y="36.7"/><vertex x="49.93" y="34.45"/><vertex x="55.13" y="35.88"/><vertex x="55.03" y="36.33"/></polygon>
  <polygon><vertex x="8.61" y="46.04"/><vertex x="8.38" y="46.02"/><vertex x="7.61" y="45.78"/><vertex x="7.02" y="45.23"/></polygon>
  <polygon><vertex x="13.55" y="23.01"/><vertex x="13.54" y="23"/><vertex x="12.95" y="22.46"/><vertex x="12.74" y="21.75"/><vertex x="14.1" y="18.95"/><vertex x="14.86" y="18.84"/><vertex x="15.3" y="22.15"/></polygon>
  <polygon><vertex x="44.56" y="44.16"/><vertex x="43.5" y="44.57"/><vertex x="40.86" y="42.94"/><vertex x="40.74" y="42.66"/><vertex x="40.58" y="41.75"/><vertex x="44.11" y="41.28"/></polygon>
  <polygon><vertex x="13.67" y="49.66"/><vertex x="14.76" y="49.81"/><vertex x="14.75" y="50.57"/><vertex x="13.37" y="51.71"/><vertex x="13.24" y="51.71"/></polygon>
  <polygon><vertex x="26.73" y="14.32"/><vertex x="26.73" y="13.6"/><vertex x="26.8" y="13.19"/><vertex x="27" y="12.55"/><vertex x="30.3" y="9.97"/><vertex x="30.24" y="12.96"/><vertex x="28.34" y="15.07"/><vertex x="27.91" y="15.23"/></polygon>
  <polygon><vertex x="12.19" y="15.55"/><vertex x="7.56" y="16.01"/><vertex x="6.37" y="14.07"/><vertex x="7.08" y="12.53"/><vertex x="8.66" y="11.9"/><vertex x="12.18" y="13.51"/><vertex x="12.47" y="14.53"/></polygon>
  <polygon><vertex x="52.05" y="15.24"/><vertex x="52.01" y="15.31"/><vertex x="50.82" y="15.75"/><vertex x="50.69" y="15.73"/><vertex x="50.35" y="13.3"/><vertex x="52.09" y="14.53"/><vertex x="52.13" y="14.95"/></polygon>
  <polygon><vertex x="21.97" y="36.22"/><vertex x="22.27" y="35.76"/><vertex x="24.7" y="35.93"/><vertex x="23.72" y="37.11"/><vertex x="23.57" y="37.13"/><vertex x="22.93" y="37.11"/><vertex x="22.9" y="37.11"/></polygon>
  <polygon><vertex x="22.2" y="12.88"/><vertex x="20.82" y="13.21"/><vertex x="18.03" y="11.33"/><vertex x="19.47" y="10.46"/></polygon>
  <polygon><vertex x="54.8" y="26.58"/><vertex x="54.69" y="26.56"/><vertex x="54.11" y="26.16"/><vertex x="53.52" y="24.67"/><vertex x="53.67" y="23.51"/><vertex x="53.82" y="23.24"/><vertex x="55.38" y="23.35"/><vertex x="55.42" y="23.39"/></polygon>
  <polygon><vertex x="39.41" y="49.64"/><vertex x="41.16" y="47.53"/><vertex x="40.91" y="50.06"/><vertex x="39.86" y="50.22"/></polygon>
  <polygon><vertex x="32.01" y="25.86"/><vertex x="31.02" y="25.38"/><vertex x="30.89" y="24.2"/><vertex x="30.94" y="24.13"/><vertex x="31.44" y="23.77"/></polygon>
  <polygon><vertex x="13.37" y="37.48"/><vertex x="13.49" y="36.29"/><vertex x="17.75" y="34.38"/><vertex x="14.49" y="39.25"/></polygon>
  <polygon><vertex x="52.36" y="45.92"/><vertex x="51.54" y="46.99"/><vertex x="50.77" y="47.19"/><vertex x="50.2" y="47.1"/><vertex x="49.47" y="46.6"/><vertex x="50.23" y="43.97"/></polygon>
  <polygon><vertex x="39.65" y="13.53"/><vertex x="40.18" y="9.72"/><vertex x="41.92" y="9.58"/><vertex x="42.75" y="10.16"/><vertex x="43.22" y="12.07"/><vertex x="43.21" y="12.1"/><vertex x="42.84" y="12.96"/><vertex x="42.02" y="13.72"/></polygon>
  <polygon><vertex x="22.39" y="49.67"/><vertex x="21.13" y="47.47"/><vertex x="21.11" y="46.12"/><vertex x="24.61" y="47.74"/><vertex x="24.58" y="47.87"/><vertex x="23.31" y="49.74"/></polygon>
  <polygon><vertex x="54.14" y="7.84"/><vertex x="53.83" y="10.09"/><vertex x="52.9" y="9.89"/><vertex x="52.71" y="9.8"/></polygon>
  <polygon><vertex x="38.66" y="24.42"/><vertex x="38.6" y="24.09"/><vertex x="39.88" y="22.42"/><vertex x="41.96" y="23.22"/><vertex x="39.8" y="25.3"/></polygon>
  <polygon><vertex x="38.08" y="40.18"/><vertex x="36.78" y="39.97"/><vertex x="35.68" y="38.43"/><vertex x="38.23" y="39.12"/><vertex x="38.38" y="39.43"/><vertex x="38.41" y="39.59"/></polygon>
  <polygon><vertex x="41.26" y="56.66"/><vertex x="41.64" y="54.01"/><vertex x="42.95" y="53.2"/><vertex x="44.18" y="53.21"/><vertex x="45.14" y="54.48"/><vertex x="44.97" y="55.46"/><vertex x="43.35" y="57.03"/><vertex x="42.25" y="57.18"/></polygon>
  <polygon><vertex x="28.68" y="51.25"/><vertex x="28.86" y="50.9"/><vertex x="34.42" y="50.77"/><vertex x="30.63" y="55.41"/><vertex x="30.23" y="55.25"/><vertex x="29.55" y="54.82"/></polygon>
  <polygon><vertex x="17.38" y="28.78"/><vertex x="16.9" y="28.55"/><vertex x="16.2" y="26.39"/><vertex x="16.85" y="26.51"/><vertex x="18.24" y="27.9"/></polygon>
  <polygon><vertex x="47.86" y="25.5"/><vertex x="45.69" y="24.39"/><vertex x="45.7" y="24.35"/><vertex x="48.18" y="24.41"/><vertex x="48.3" y="24.81"/></polygon>
  <polygon><vertex x="9.68" y="33.92"/><vertex x="9.53" y="34"/><vertex x="9.44" y="34.02"/><vertex x="8.33" y="33.77"/><vertex x="7.66" y="32.52"/><vertex x="8.1" y="32.28"/><vertex x="9.29" y="32.66"/><vertex x="9.86" y="33.58"/></polygon>
  <polygon><vertex x="23.62" y="22.31"/><vertex x="22.8" y="21.6"/><vertex x="23.19" y="20.59"/><vertex x="23.7" y="20.52"/><vertex x="24.74" y="20.95"/><vertex x="24.78" y="21"/><vertex x="25.11" y="21.72"/></polygon>
  <polygon><vertex x="42.41" y="6.4"/><vertex x="41.71" y="5.61"/><vertex x="42.68" y="3.97"/><vertex x="43.2" y="4.5"/><vertex x="42.98" y="6.28"/><vertex x="42.94" y="6.31"/><vertex x="42.92" y="6.33"/><vertex x="42.87" y="6.36"/></polygon>
  <polygon><vertex x="4.85" y="54.07"/><vertex x="3.98" y="51.29"/><vertex x="5.56" y="49.51"/><vertex x="8.52" y="52.75"/></polygon>
  <polygon><vertex x="33.21" y="6.51"/><vertex x="32.61" y="6.13"/><vertex x="32.34" y="5.53"/><vertex x="33.19" y="4.7"/><vertex x="34.71" y="5.61"/></polygon>
  <polygon><vertex x="42.17" y="31.54"/><vertex x="42.11" y="30.9"/><vertex x="42.42" y="30.33"/><vertex x="43.05" y="30.27"/><vertex x="44.07" y="32.09"/></polygon>
  <polygon><vertex x="23.65" y="5.9"/><vertex x="23.39" y="6.19"/><vertex x="21.83" y="6.2"/><vertex x="20.96" y="5.64"/><vertex x="21.55" y="4.63"/><vertex x="23.11" y="5"/></polygon>
  <polygon><vertex x="35.43" y="18.89"/><vertex x="36.02" y="16.97"/><vertex x="37.92" y="16.51"/><vertex x="38.21" y="16.99"/><vertex x="37.84" y="19.25"/><vertex x="37.72" y="19.43"/><vertex x="37.43" y="19.76"/></polygon>
</environment>

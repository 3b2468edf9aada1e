<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated: scripts/generate_world.py clutter 3 (the parameters are in
     the script's header, fixed before any strategy was run here; never edit this
     file by hand). 63 x 63, 40 obstacles of 40 wanted, 2 beacons. -->
<environment width="63" height="63" start="5 5 0">
  <polygon beacon="true">
    <vertex x="25.5" y="28.5"/><vertex x="28.5" y="28.5"/><vertex x="28.5" y="31.5"/><vertex x="25.5" y="31.5"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="34.5" y="31.5"/><vertex x="37.5" y="31.5"/><vertex x="37.5" y="34.5"/><vertex x="34.5" y="34.5"/>
  </polygon>
  <polygon><vertex x="12.68" y="47.19"/><vertex x="11.77" y="45.97"/><vertex x="12.2" y="44.52"/><vertex x="13" y="43.94"/><vertex x="15.46" y="43.74"/></polygon>
  <polygon><vertex x="32.85" y="50.28"/><vertex x="30.56" y="48.82"/><vertex x="29.9" y="47.39"/><vertex x="29.71" y="45.5"/><vertex x="33.18" y="46.91"/><vertex x="33.43" y="47.71"/></polygon>
  <polygon><vertex x="22.22" y="24.28"/><vertex x="20.9" y="23.23"/><vertex x="20.17" y="19.08"/><vertex x="20.22" y="19.05"/><vertex x="23.83" y="22.03"/><vertex x="23.71" y="24.05"/></polygon>
  <polygon><vertex x="56.19" y="31.36"/><vertex x="56.05" y="31.38"/><vertex x="54.42" y="28.78"/><vertex x="56.3" y="29.98"/></polygon>
  <polygon><vertex x="51.87" y="39.94"/><vertex x="51.43" y="36.42"/><vertex x="51.77" y="35.89"/><vertex x="55.42" y="37.49"/><vertex x="55.27" y="38.54"/><vertex x="53.71" y="40.33"/></polygon>
  <polygon><vertex x="37.89" y="39.53"/><vertex x="38.81" y="39.08"/><vertex x="39.3" y="38.95"/><vertex x="42.52" y="39.2"/><vertex x="43.08" y="42.22"/><vertex x="38.63" y="42.6"/></polygon>
  <polygon><vertex x="44.77" y="22.01"/><vertex x="44.58" y="22.13"/><vertex x="43.62" y="22.11"/><vertex x="43.22" y="21.78"/><vertex x="44.86" y="20.38"/><vertex x="45.02" y="20.6"/><vertex x="45.18" y="21.15"/></polygon>
  <polygon><vertex x="43.22" y="57.5"/><vertex x="44.18" y="56"/><vertex x="44.55" y="56.1"/><vertex x="44.81" y="56.95"/></polygon>
  <polygon><vertex x="27.88" y="12.32"/><vertex x="25.39" y="10.2"/><vertex x="25.5" y="9.44"/><vertex x="26.43" y="8.38"/><vertex x="26.63" y="8.3"/><vertex x="28.46" y="8.62"/><vertex x="28.67" y="8.8"/></polygon>
  <polygon><vertex x="7.66" y="48.97"/><vertex x="8.73" y="49.54"/><vertex x="8.72" y="49.54"/><vertex x="8.57" y="49.58"/><vertex x="8.52" y="49.59"/></polygon>
  <polygon><vertex x="16.98" y="57.05"/><vertex x="17.31" y="53.34"/><vertex x="17.39" y="53.24"/><vertex x="22.39" y="53.53"/><vertex x="22.08" y="57.68"/></polygon>
  <polygon><vertex x="41.55" y="15.36"/><vertex x="39.64" y="14.12"/><vertex x="39.58" y="13.98"/><vertex x="39.62" y="12.43"/><vertex x="41.83" y="13.22"/><vertex x="42.14" y="14.4"/><vertex x="42.12" y="14.62"/></polygon>
  <polygon><vertex x="17.64" y="6.22"/><vertex x="17.78" y="5.62"/><vertex x="17.98" y="5.34"/><vertex x="18.99" y="4.92"/><vertex x="20.04" y="5.71"/><vertex x="20.05" y="6.1"/><vertex x="19.19" y="7.1"/><vertex x="17.8" y="6.71"/></polygon>
  <polygon><vertex x="56.39" y="20.11"/><vertex x="56.47" y="20.03"/><vertex x="58.09" y="19.87"/><vertex x="58.19" y="20.04"/><vertex x="58.24" y="20.33"/><vertex x="58.23" y="20.37"/><vertex x="58.17" y="20.59"/><vertex x="56.37" y="21.32"/></polygon>
  <polygon><vertex x="58.3" y="56.47"/><vertex x="59.37" y="56.47"/><vertex x="59.55" y="57.67"/><vertex x="59.3" y="58.01"/><vertex x="59.25" y="58.06"/><vertex x="59.03" y="58.22"/><vertex x="58.33" y="58.35"/><vertex x="58.1" y="58.26"/></polygon>
  <polygon><vertex x="30.61" y="23.77"/><vertex x="30.93" y="22.91"/><vertex x="32.44" y="21.89"/><vertex x="34.36" y="23.35"/><vertex x="31.7" y="25.51"/><vertex x="31.57" y="25.47"/></polygon>
  <polygon><vertex x="47.46" y="8.04"/><vertex x="47.04" y="7.7"/><vertex x="47.02" y="5.95"/><vertex x="47.53" y="5.8"/><vertex x="49.08" y="5.92"/><vertex x="49.18" y="5.95"/><vertex x="50.62" y="6.59"/><vertex x="51.61" y="7.69"/></polygon>
  <polygon><vertex x="22.34" y="41.48"/><vertex x="21.85" y="41.31"/><vertex x="21.29" y="40.84"/><vertex x="20.87" y="39.75"/><vertex x="23.27" y="38.46"/></polygon>
  <polygon><vertex x="29.71" y="17.8"/><vertex x="28.76" y="17.78"/><vertex x="27.85" y="15.81"/><vertex x="28.19" y="15.42"/><vertex x="28.32" y="15.34"/><vertex x="29.53" y="15.3"/><vertex x="30.44" y="16.26"/></polygon>
  <polygon><vertex x="18.92" y="29.23"/><vertex x="20.06" y="28.11"/><vertex x="20.46" y="28.07"/><vertex x="20.97" y="28.34"/><vertex x="20.18" y="29.49"/></polygon>
  <polygon><vertex x="50.02" y="46.21"/><vertex x="49.69" y="45.35"/><vertex x="51.16" y="43.87"/><vertex x="51.59" y="44.47"/><vertex x="51.53" y="45.18"/><vertex x="50.32" y="46.3"/></polygon>
  <polygon><vertex x="5.8" y="35.4"/><vertex x="4.74" y="33.78"/><vertex x="6.38" y="31.15"/><vertex x="6.52" y="31.21"/><vertex x="8" y="32.34"/><vertex x="9.39" y="35.02"/><vertex x="9.17" y="36.38"/></polygon>
  <polygon><vertex x="21.43" y="45.86"/><vertex x="22.47" y="45.42"/><vertex x="24.71" y="46.21"/><vertex x="24.94" y="47.75"/><vertex x="23.42" y="49.16"/><vertex x="20.97" y="48.62"/></polygon>
  <polygon><vertex x="13.63" y="16.29"/><vertex x="13.38" y="12.49"/><vertex x="14.89" y="11.8"/><vertex x="15.55" y="16.82"/><vertex x="15.52" y="16.84"/><vertex x="15.24" y="16.93"/></polygon>
  <polygon><vertex x="41.21" y="5.68"/><vertex x="41.21" y="5.2"/><vertex x="41.21" y="5.19"/><vertex x="42.48" y="4.21"/><vertex x="43.44" y="5.85"/><vertex x="43.32" y="6.09"/><vertex x="43.31" y="6.1"/></polygon>
  <polygon><vertex x="15.59" y="38.29"/><vertex x="15.55" y="37.27"/><vertex x="15.58" y="37.2"/><vertex x="15.72" y="36.99"/><vertex x="16.22" y="36.84"/><vertex x="17.14" y="37.81"/><vertex x="17.2" y="38.04"/><vertex x="17.2" y="38.75"/></polygon>
  <polygon><vertex x="4.6" y="57.2"/><vertex x="4.62" y="56.76"/><vertex x="6.65" y="57.63"/><vertex x="6.34" y="57.99"/></polygon>
  <polygon><vertex x="36.33" y="16.09"/><vertex x="37.33" y="17.78"/><vertex x="37.21" y="18.07"/><vertex x="37.17" y="18.16"/><vertex x="36.3" y="18.99"/><vertex x="35.73" y="19.2"/><vertex x="33.9" y="18.64"/><vertex x="33.81" y="18.47"/></polygon>
  <polygon><vertex x="18.12" y="34.26"/><vertex x="17.3" y="34.16"/><vertex x="17.23" y="32.16"/><vertex x="18.44" y="32.23"/><vertex x="18.92" y="33.06"/></polygon>
  <polygon><vertex x="39.88" y="55.92"/><vertex x="39.79" y="55.96"/><vertex x="39.3" y="56.03"/><vertex x="38.28" y="55.73"/></polygon>
  <polygon><vertex x="30.9" y="55.29"/><vertex x="30.52" y="54.12"/><vertex x="30.67" y="53.76"/><vertex x="33.2" y="54.63"/><vertex x="33.28" y="55.04"/><vertex x="33.13" y="55.63"/></polygon>
  <polygon><vertex x="7.01" y="13.81"/><vertex x="6.67" y="9.32"/><vertex x="6.9" y="9.42"/><vertex x="8.29" y="12.7"/><vertex x="8.24" y="12.8"/></polygon>
  <polygon><vertex x="32.63" y="6.54"/><vertex x="33.34" y="4.92"/><vertex x="33.59" y="4.68"/><vertex x="34.78" y="4.19"/><vertex x="36.74" y="8.65"/><vertex x="36.6" y="8.84"/><vertex x="36.55" y="8.9"/></polygon>
  <polygon><vertex x="43.41" y="50.71"/><vertex x="41.65" y="47.82"/><vertex x="42" y="47.24"/><vertex x="42.96" y="47.11"/><vertex x="45.69" y="49.18"/><vertex x="46.11" y="50.59"/></polygon>
  <polygon><vertex x="45.6" y="30.5"/><vertex x="51.07" y="29.65"/><vertex x="51.08" y="30.93"/><vertex x="48.22" y="32.89"/><vertex x="48.2" y="32.89"/><vertex x="45.61" y="30.6"/></polygon>
  <polygon><vertex x="7.75" y="19.12"/><vertex x="7.53" y="18.86"/><vertex x="7.36" y="17.91"/><vertex x="8.8" y="16.62"/><vertex x="9.97" y="17.34"/><vertex x="10.06" y="17.59"/><vertex x="9.97" y="18.46"/><vertex x="9" y="19.37"/></polygon>
  <polygon><vertex x="58.73" y="49.06"/><vertex x="60.23" y="48.12"/><vertex x="60.25" y="48.18"/><vertex x="60.26" y="48.65"/></polygon>
  <polygon><vertex x="31.73" y="40.32"/><vertex x="31.39" y="39.51"/><vertex x="31.4" y="38.77"/><vertex x="32.45" y="37.79"/><vertex x="32.47" y="37.8"/><vertex x="32.92" y="38.21"/><vertex x="32.52" y="40.6"/></polygon>
  <polygon><vertex x="48.12" y="15.89"/><vertex x="48.01" y="15.65"/><vertex x="48.37" y="13.64"/><vertex x="49.3" y="13.58"/><vertex x="49.38" y="13.62"/><vertex x="50.36" y="16.27"/></polygon>
  <polygon><vertex x="57.76" y="7.15"/><vertex x="57.74" y="7.15"/><vertex x="56.31" y="6.69"/><vertex x="55.44" y="4.15"/><vertex x="55.47" y="4.06"/><vertex x="56.79" y="3.76"/><vertex x="57.19" y="4.05"/></polygon>
</environment>

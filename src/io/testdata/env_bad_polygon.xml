<?xml version="1.0"?>
<environment width="50" height="50">
  <polygon><vertex x="1" y="1"/><vertex x="3" y="1"/><vertex x="3" y="3"/></polygon>
  <!-- a bow-tie with non-zero signed area: its edges 1 and 3 cross -->
  <polygon>
    <vertex x="10" y="10"/><vertex x="20" y="20"/><vertex x="20" y="10"/><vertex x="10" y="16"/>
  </polygon>
</environment>

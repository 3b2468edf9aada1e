<?xml version="1.0"?>
<environment width="40" height="30">
  <polygon>
    <vertex x="20" y="10"/><vertex x="24" y="10"/><vertex x="22" y="14"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="30" y="20"/><vertex x="32" y="20"/><vertex x="32" y="22"/><vertex x="30" y="22"/>
  </polygon>
</environment>

<root>
  <tests>1</tests>
  <environment width="50" height="50">
    <polygon beacon="true">
      <vertex x="23" y="23"/><vertex x="27" y="23"/>

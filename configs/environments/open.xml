<?xml version="1.0" encoding="UTF-8"?>
<!-- An open 50 x 50 world with one central beacon (thesis 5.1, environment one, without its
     obstacles). Referred to by configs/referenced.xml; its name, "open", enters the test seeds. -->
<environment width="50" height="50">
  <polygon beacon="true">
    <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
  </polygon>
</environment>

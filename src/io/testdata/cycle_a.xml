<?xml version="1.0"?>
<!-- cycle_a.xml refers to cycle_b.xml ... -->
<environment file="cycle_b.xml"/>

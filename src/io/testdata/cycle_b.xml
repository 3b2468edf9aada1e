<?xml version="1.0"?>
<!-- ... and cycle_b.xml refers back to cycle_a.xml, closing the cycle. -->

<environment file="cycle_a.xml"/>

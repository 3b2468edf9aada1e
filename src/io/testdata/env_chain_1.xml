<?xml version="1.0"?>
<!-- One link of a chain: the environment itself is in env_chain_2.xml. -->
<environment file="env_chain_2.xml"/>

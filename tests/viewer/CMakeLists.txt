# End-to-end viewer tests: the scout binary drawing under a private Xvfb server.

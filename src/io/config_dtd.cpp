#include "io/config.h"

namespace scout::io {

namespace {
// The seed's Listing 1 with `<!ELEMENT`, real ATTLISTs and quadrantsV/seekV in default's
// content model, plus Scout's optional extensions (see docs/config.md). Numbers are CDATA here
// and checked by the loader, which also knows units, ranges and defaults.
constexpr std::string_view kDtd =
    R"dtd(<!ELEMENT root (tests, seed?, stepRate?, stuckDistance?, stuckTime?, environment, robot,
  behaviour, display, results?)>
<!ELEMENT tests (#PCDATA)>
<!ELEMENT seed (#PCDATA)>
<!ELEMENT stepRate (#PCDATA)>
<!ELEMENT stuckDistance (#PCDATA)>
<!ELEMENT stuckTime (#PCDATA)>
<!ELEMENT results (#PCDATA)>
<!ELEMENT environment (start?, polygon*)>
<!ATTLIST environment
  width CDATA #IMPLIED
  height CDATA #IMPLIED
  file CDATA #IMPLIED
  name CDATA #IMPLIED
  unknown (obstacle|free) #IMPLIED
  start CDATA #IMPLIED>
<!ELEMENT polygon (vertex+)>
<!ATTLIST polygon beacon (true|false) "false">
<!ELEMENT vertex EMPTY>
<!ATTLIST vertex
  x CDATA #REQUIRED
  y CDATA #REQUIRED
  angle CDATA #IMPLIED>
<!ELEMENT robot (start?, moveRate, turnRate, lidarRate, noise, turnNoise?, detector?)>
<!ATTLIST robot
  width CDATA #REQUIRED
  height CDATA #REQUIRED>
<!ELEMENT start (vertex)>
<!ELEMENT moveRate (#PCDATA)>
<!ELEMENT turnRate (#PCDATA)>
<!ELEMENT lidarRate (#PCDATA)>
<!ELEMENT noise (#PCDATA)>
<!ELEMENT turnNoise (#PCDATA)>
<!ELEMENT detector EMPTY>
<!ATTLIST detector
  maxRange CDATA #IMPLIED
  rangeNoise CDATA #IMPLIED>
<!ELEMENT behaviour (grid, collisionThreshold?, strategy, param*)>
<!ELEMENT grid (startGran, minGran, split)>
<!ELEMENT startGran (#PCDATA)>
<!ELEMENT minGran (#PCDATA)>
<!ELEMENT split (#PCDATA)>
<!ELEMENT collisionThreshold (#PCDATA)>
<!ELEMENT strategy (#PCDATA)>
<!ELEMENT param EMPTY>
<!ATTLIST param
  name CDATA #REQUIRED
  value CDATA #REQUIRED>
<!ELEMENT display (default, runtime)>
<!ATTLIST display
  width CDATA #REQUIRED
  height CDATA #REQUIRED>
<!ELEMENT default (robotV?, lidarV?, obstaclesV?, beaconsV?, overlayV?, collisionV?,
  detectorV?, ellipsesV?, pathV?, gridV?, mappingsV?, verticesV?, trackerV?, quadrantsV?,
  seekV?, debugV?)>
<!ELEMENT robotV EMPTY>
<!ELEMENT lidarV EMPTY>
<!ELEMENT obstaclesV EMPTY>
<!ELEMENT beaconsV EMPTY>
<!ELEMENT overlayV EMPTY>
<!ELEMENT collisionV EMPTY>
<!ELEMENT detectorV EMPTY>
<!ELEMENT ellipsesV EMPTY>
<!ELEMENT pathV EMPTY>
<!ELEMENT gridV EMPTY>
<!ELEMENT mappingsV EMPTY>
<!ELEMENT verticesV EMPTY>
<!ELEMENT trackerV EMPTY>
<!ELEMENT quadrantsV EMPTY>
<!ELEMENT seekV EMPTY>
<!ELEMENT debugV EMPTY>
<!ELEMENT runtime (#PCDATA)>
)dtd";
}  // namespace

std::string_view config_dtd() {
  return kDtd;
}

}  // namespace scout::io

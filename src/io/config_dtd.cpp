#include <iterator>
#include <string>
#include <vector>

#include "core/strategy/strategy.h"
#include "io/config.h"

namespace scout::io {

namespace {
// The seed's Listing 1 with `<!ELEMENT`, real ATTLISTs and its quadrantsV/seekV in default's
// content model, plus Scout's optional extensions (see docs/config.md). Numbers are CDATA here
// and checked by the loader, which also knows units, ranges and defaults. The strategies' overlays
// (their declared layers: trackerV, quadrantsV, seekV, …) come from the registry, between the
// viewer's world overlays and debugV.
constexpr std::string_view kHead =
    R"dtd(<!ELEMENT root (tests, seed?, stepRate?, stuckDistance?, stuckTime?, truthCell?,
  mapThreshold?, environment, robot, behaviour, display, results?)>
<!ELEMENT tests (#PCDATA)>
<!ELEMENT seed (#PCDATA)>
<!ELEMENT stepRate (#PCDATA)>
<!ELEMENT stuckDistance (#PCDATA)>
<!ELEMENT stuckTime (#PCDATA)>
<!ELEMENT truthCell (#PCDATA)>
<!ELEMENT mapThreshold (#PCDATA)>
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
<!ELEMENT robot (start?, moveRate, turnRate, lidarRate, noise, turnNoise?, detector?, lidar?)>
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
<!ELEMENT lidar EMPTY>
<!ATTLIST lidar
  beams CDATA #REQUIRED
  fov CDATA #IMPLIED
  rate CDATA #IMPLIED
  maxRange CDATA #IMPLIED
  rangeNoise CDATA #IMPLIED>
<!ELEMENT behaviour (grid, occupancy?, collisionThreshold?, strategy, param*)>
<!ELEMENT occupancy EMPTY>
<!ATTLIST occupancy cell CDATA #IMPLIED>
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
)dtd";

/// The viewer's overlays before the strategies' layers in <default>, and after them.
constexpr std::string_view kViewerOverlays[] = {
    "robot",    "lidar", "obstacles", "beacons",   "overlay",  "collision", "detector",
    "ellipses", "path",  "grid",      "occupancy", "mappings", "vertices"};
constexpr std::string_view kLastOverlays[] = {"debug"};

constexpr std::string_view kTail = R"dtd(<!ELEMENT runtime (#PCDATA)>
)dtd";

std::string make_dtd() {
  std::vector<std::string> names(std::begin(kViewerOverlays), std::end(kViewerOverlays));
  for (const DrawLayer& l : strategy_layers()) names.push_back(l.name);
  names.insert(names.end(), std::begin(kLastOverlays), std::end(kLastOverlays));
  std::string dtd(kHead);
  // <default>'s content model, wrapped before a line would pass 92 characters.
  std::string line = "<!ELEMENT default (";
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string item = names[k] + "V?" + (k + 1 < names.size() ? "," : ")>");
    if (k == 0) {
      line += item;
    } else if (line.size() + 1 + item.size() > 92) {
      dtd += line + "\n";
      line = "  " + item;
    } else {
      line += " " + item;
    }
  }
  dtd += line + "\n";
  for (const std::string& n : names) dtd += "<!ELEMENT " + n + "V EMPTY>\n";
  dtd += kTail;
  return dtd;
}
}  // namespace

std::string_view config_dtd() {
  static const std::string dtd = make_dtd();
  return dtd;
}

}  // namespace scout::io

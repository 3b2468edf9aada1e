#include "io/suite.h"

namespace scout::io {

namespace {
// The suite file's declarations. They extend the config DTD (config_dtd()) and reuse its
// elements: tests, runtime, seed, environment, strategy, param.
constexpr std::string_view kSuiteDtd =
    R"dtd(<!ELEMENT suite (base, tests?, runtime?, seed?, environments, strategies, (set | sweep)*)>
<!ATTLIST suite name CDATA #IMPLIED>
<!ELEMENT base EMPTY>
<!ATTLIST base file CDATA #REQUIRED>
<!ELEMENT environments (environment+)>
<!ELEMENT strategies (strategy, param*)+>
<!ELEMENT set EMPTY>
<!ATTLIST set
  name CDATA #REQUIRED
  value CDATA #REQUIRED>
<!ELEMENT sweep EMPTY>
<!ATTLIST sweep
  name CDATA #REQUIRED
  values CDATA #REQUIRED>
)dtd";
}  // namespace

std::string_view suite_dtd() {
  return kSuiteDtd;
}

}  // namespace scout::io

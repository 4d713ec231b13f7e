// SHA-256 (FIPS 180-4, "Secure Hash Standard", section 6.2), for the report page's
// Content-Security-Policy: a browser runs an inline script or style only when the policy names
// its hash, so that nothing else a results file smuggles into the page can run.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace oitref {

std::array<std::uint8_t, 32> sha256(std::string_view bytes);

}  // namespace oitref

// Strategy's default contended-mode entry points, which throw std::logic_error (strategy.h).
#include "strategy.h"

#include <stdexcept>

namespace oitref {

void Strategy::insertTile(TileWork&) const {
    throw std::logic_error("this strategy has no contended mode");
}

void Strategy::resolveTile(TileWork&, Image&) const {
    throw std::logic_error("this strategy has no contended mode");
}

}  // namespace oitref

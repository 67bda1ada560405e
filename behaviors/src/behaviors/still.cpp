#include "behaviors/still.hpp"

#include "behaviors/common.hpp"

namespace edi::behaviors {

using detail::load;

Still::Still(const std::string& dir, const ControlSpace& space)
    : FuzzyBehavior("STILL", load(dir, "still.rules", space)) {}

}  // namespace edi::behaviors

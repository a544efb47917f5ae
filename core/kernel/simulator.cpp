#include "kernel/simulator.hpp"

namespace vertisim::kernel {

// The two event sets the kernel ships: instantiated once here rather than in every user.
template class BasicSimulator<QuaternaryHeapEventSet>;
template class BasicSimulator<BinaryHeapEventSet>;

}  // namespace vertisim::kernel

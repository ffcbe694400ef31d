// One interface, several Visualization Unit back ends (golden, hls, later rtl):
// the same frame and rays go to each, and their results are compared.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "rbc_format.hpp"
#include "vu_types.hpp"

namespace rbcvr {

// Everything a VU can see of the world during a frame.
struct FrameSetup {
  const RbcImage* image = nullptr;     // host memory image
  const uint8_t* weights = nullptr;    // weight PROM, kWeightTableSize entries
  FrameParams frame;
};

class VuBackend {
 public:
  virtual ~VuBackend() = default;
  virtual std::string name() const = 0;
  // Runs every ray; results[i] belongs to rays[i]. Must not depend on threads.
  virtual void run(const FrameSetup& setup, const std::vector<RayParams>& rays,
                   std::vector<RayResult>& results) = 0;
};

// The golden model, spread over `threads` threads (0: all cores).
std::unique_ptr<VuBackend> make_golden_backend(int threads = 0);

// Backends by name ("golden", "hls", ...), for the CLI; throws naming the unknown one.
std::unique_ptr<VuBackend> make_backend(const std::string& name, int threads = 0);
void register_backend(const std::string& name, std::unique_ptr<VuBackend> (*factory)(int threads));
std::vector<std::string> backend_names();

// Checks that a frame fits the image it is rendered against; throws naming the field.
void check_frame(const FrameSetup& setup);

}  // namespace rbcvr

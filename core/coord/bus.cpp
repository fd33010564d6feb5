#include "core/coord/bus.hpp"

namespace lockstep::core::coord {

InProcessBus::InProcessBus(std::function<Endpoint*(RobotId)> endpoint, std::size_t robots,
                           std::function<void(const Message&)> trace)
    : endpoint_(std::move(endpoint)), robots_(robots), trace_(std::move(trace)) {}

void InProcessBus::publish(Message m) {
  if (trace_) trace_(m);
  queue_.push_back(std::move(m));
}

void InProcessBus::flush() {
  if (flushing_) return;  // the outer flush delivers what is published while delivering
  flushing_ = true;
  while (!queue_.empty()) {
    const Message m = std::move(queue_.front());
    queue_.pop_front();
    if (m.to.valid()) {
      if (Endpoint* e = endpoint_(m.to)) e->onMessage(m);
      continue;
    }
    for (std::size_t r = 0; r < robots_; ++r) {
      const RobotId id = RobotId::fromIndex(r);
      if (id == m.from) continue;
      if (Endpoint* e = endpoint_(id)) e->onMessage(m);
    }
  }
  flushing_ = false;
}

}  // namespace lockstep::core::coord

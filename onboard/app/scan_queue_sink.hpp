// ScanQueueSink: the LmsDriver's ScanSink in the onboard loop. It copies each
// decoded scan into a BoundedQueue so that the Sick intake task (read,
// frame, decode) stays short and the fit runs as its own task of the
// schedule, measured on its own; a scan that finds the queue full is dropped
// and counted (the fit has fallen behind by the whole queue).
//
// Memory: none of its own; the queue's storage belongs to the loop, sized
// from runtime.scan_queue. on_scan() is O(beams) (one LmsScan copy).
#pragma once

#include "onboard/runtime/bounded_queue.hpp"
#include "onboard/sick/lms_scan.hpp"
#include "onboard/sick/scan_sink.hpp"

namespace nbvscout::app {

class ScanQueueSink final : public sick::ScanSink {
 public:
  explicit ScanQueueSink(runtime::BoundedQueue<sick::LmsScan>& queue) noexcept : queue_(queue) {}
  void on_scan(const sick::LmsScan& scan) noexcept override { (void)queue_.push(scan); }

 private:
  runtime::BoundedQueue<sick::LmsScan>& queue_;
};

}  // namespace nbvscout::app

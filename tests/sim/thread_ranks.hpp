#pragma once
// A RankGroup of threads in one process, for testing the spreading of Monte Carlo runs without MPI: rank r of
// ThreadRanks(n) is used by the r-th of n threads, and all_gather meets them at a barrier.
#include <barrier>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim/rank_group.hpp"

namespace auvplan::sim::testing {

class ThreadRanks {
 public:
  explicit ThreadRanks(int size) : size_(size), slots_(static_cast<std::size_t>(size)), sync_(size) {}

  class Rank final : public RankGroup {
   public:
    Rank(ThreadRanks& all, int rank) : all_(all), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return all_.size_; }
    std::vector<std::string> all_gather(const std::string& mine) override {
      all_.slots_[static_cast<std::size_t>(rank_)] = mine;
      all_.sync_.arrive_and_wait();
      std::vector<std::string> out = all_.slots_;
      all_.sync_.arrive_and_wait();  // every rank has its copy before the next exchange writes the slots
      return out;
    }

   private:
    ThreadRanks& all_;
    int rank_;
  };

  // Runs body(rank) on one thread per rank and waits for all.
  void run(const std::function<void(RankGroup&)>& body) {
    std::vector<std::thread> threads;
    std::vector<std::unique_ptr<Rank>> ranks;
    for (int r = 0; r < size_; ++r) ranks.push_back(std::make_unique<Rank>(*this, r));
    for (int r = 0; r < size_; ++r) threads.emplace_back([&, r] { body(*ranks[static_cast<std::size_t>(r)]); });
    for (auto& t : threads) t.join();
  }

 private:
  int size_;
  std::vector<std::string> slots_;
  std::barrier<> sync_;
};

}  // namespace auvplan::sim::testing

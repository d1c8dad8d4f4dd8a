// The GA's tasks and results as bytes, for dealers that send them to other processes (MPI):
// every double and integer copied bit for bit, so a task run elsewhere gives the result it
// gives here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/evolution/evolution.h"

namespace animat {

std::string encode_batch(const TaskBatch& batch);
TaskBatch decode_batch(const std::string& bytes);
std::string encode_results(const std::vector<TaskResult>& results);
std::vector<TaskResult> decode_results(const std::string& bytes);

}  // namespace animat

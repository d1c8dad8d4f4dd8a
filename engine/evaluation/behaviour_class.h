// The paper's classes of swimming (Joachimczak et al. 2013, section 4): whole-body pulsation
// (fast expansion and slow contraction, or the reverse), a tail, undulation, fins. Assigned by
// a stated rule from the activation traces (e - c of every cell, every step) of free swimming
// and the body's shape:
//  - still: no cell's activation varies by more than 1e-3;
//  - pulsation: the cells swing together: the mean over cells of the correlation between a
//    cell's activation and the body's mean activation is at least 0.9. Fast expansion when the
//    mean activation rises during less than half the steps of its swings, else fast
//    contraction;
//  - otherwise the actuation is uneven. With cells placed along the main axis (rear 0, front 1)
//    and across it (distance from the axis over the largest one): a tail when the cells of the
//    rear third swing at least twice as much (standard deviation of activation) as the others;
//    fins when the outer third across the axis swings at least twice as much as the inner
//    cells; undulation when neither (a wave along the body).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace animat {

struct ActivationTrace {
  int cells = 0;
  std::vector<double> activation;  // step-major: activation[t * cells + i]
  std::vector<double> along;       // per cell: position along the main axis, rear 0, front 1
  std::vector<double> across;      // per cell: |distance from the axis| / the largest, 0..1
};

struct BehaviourClass {
  std::string name;            // still, pulsation, tail, fins, undulation
  std::string detail;          // e.g. "fast expansion, slow contraction"
  double synchrony = 0.0;      // mean correlation of a cell's activation with the body's mean
  double rise_fraction = 0.0;  // of the mean activation's steps, the share spent rising
};

BehaviourClass classify_behaviour(const ActivationTrace& t);

}  // namespace animat

#include "evaluator_binding.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/settings.hpp>

namespace py = pybind11;

namespace frenetix::python {

namespace {

/// Grids larger than this are refused: each candidate holds six channels over the horizon
/// (1.5 kB at 31 steps), so 2 million candidates take 3 GB.
constexpr std::size_t kMaxCandidates = 2'000'000;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<Vec2> reference_points(const Array& ref) {
    if (ref.ndim() != 2 || ref.shape(1) != 2)
        throw std::invalid_argument("reference: expected an (N, 2) array of x, y");
    const auto r = ref.unchecked<2>();
    std::vector<Vec2> pts;
    for (py::ssize_t i = 0; i < r.shape(0); ++i)
        pts.push_back({r(i, 0), r(i, 1)});
    return pts;  // the frame refuses fewer than 3, repeated or non-finite points
}

void require_axis(const std::vector<double>& v, const char* name, bool positive) {
    if (v.empty())
        throw std::invalid_argument(std::string(name) + ": empty");
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i]) || (positive && v[i] <= 0.0))
            throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                        "] is not a finite" + (positive ? " positive" : "") +
                                        " number");
        if (i > 0 && v[i] <= v[i - 1])
            throw std::invalid_argument(std::string(name) + " must be strictly ascending");
    }
}

template <typename T>
py::array_t<T> array_of(std::size_t n) {
    return py::array_t<T>(static_cast<py::ssize_t>(n));
}

template <typename T>
py::array_t<T> copy_of(std::span<const T> v) {
    py::array_t<T> out = array_of<T>(v.size());
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

class PyEvaluator {
  public:
    PyEvaluator(const Array& reference, const std::string& vehicles, int vehicle_type, int threads,
                int block_size, const std::string& planner_config)
        : frame_(reference_points(reference)) {
        sampling::SamplingConfig sampling;
        costs::CostWeights weights;
        if (!planner_config.empty()) {
            const planner::PlannerSettings s = planner::load_planner_settings(planner_config);
            sampling = s.sampling;
            weights = s.costs;
        }
        if (threads < 1 || block_size < 1)
            throw std::invalid_argument("threads and block_size must be at least 1");
        horizon_ = sampling.horizon;
        planner::EvaluatorConfig cfg;
        cfg.threads = threads;
        cfg.block_size = block_size;
        evaluator_ = std::make_unique<planner::Evaluator>(
            frame_, load_vehicle(vehicles, vehicle_type), sampling, weights, cfg);
    }

    py::dict evaluate(const std::array<double, 6>& start, const std::vector<double>& end_times,
                      const std::vector<double>& end_speeds, const std::vector<double>& end_offsets,
                      double desired_speed) {
        planner::EvaluationRequest r = request(start, end_times, end_speeds, end_offsets);
        r.desired_speed = desired_speed;
        const auto lock = lock_without_gil();
        {
            py::gil_scoped_release release;
            evaluator_->evaluate(r);
        }
        return result_dict();
    }

    py::dict trajectory(std::size_t c) {
        const auto lock = lock_without_gil();
        if (c >= evaluator_->candidate_count())
            throw py::index_error("candidate " + std::to_string(c) + " of " +
                                  std::to_string(evaluator_->candidate_count()));
        py::dict d;
        d["x"] = copy_of(evaluator_->x(c));
        d["y"] = copy_of(evaluator_->y(c));
        d["orientation"] = copy_of(evaluator_->theta(c));
        d["velocity"] = copy_of(evaluator_->v(c));
        d["acceleration"] = copy_of(evaluator_->a(c));
        d["curvature"] = copy_of(evaluator_->kappa(c));
        return d;
    }

    [[nodiscard]] std::size_t steps() const { return evaluator_->steps(); }

  private:
    /// One evaluation at a time per evaluator. The mutex is only ever waited for without the
    /// GIL: a thread holding it may need the GIL to build its result.
    std::unique_lock<std::mutex> lock_without_gil() {
        py::gil_scoped_release release;
        return std::unique_lock(mutex_);
    }

    planner::EvaluationRequest request(const std::array<double, 6>& start,
                                       const std::vector<double>& end_times,
                                       const std::vector<double>& end_speeds,
                                       const std::vector<double>& end_offsets) const {
        for (double x : start) {
            if (!std::isfinite(x))
                throw std::invalid_argument("start: every value must be finite");
        }
        require_axis(end_times, "end_times", true);
        require_axis(end_speeds, "end_speeds", false);
        require_axis(end_offsets, "end_offsets", false);
        if (end_times.back() > horizon_ + 1e-9)
            throw std::invalid_argument("end_times: beyond the horizon of " +
                                        std::to_string(horizon_) + " s");
        if (end_times.size() * end_speeds.size() * end_offsets.size() > kMaxCandidates)
            throw std::invalid_argument("grid: more than 2,000,000 candidates");
        planner::EvaluationRequest r;
        r.start.frenet = {start[0], start[1], start[2], start[3], start[4], start[5]};
        r.grid.end_times = end_times;
        r.grid.end_speeds = end_speeds;
        r.grid.end_offsets = end_offsets;
        return r;
    }

    py::dict result_dict() const {
        const planner::EvaluationResult& res = evaluator_->result();
        const std::size_t n = evaluator_->candidate_count();
        auto T = array_of<double>(n), s = array_of<double>(n), v = array_of<double>(n),
             d = array_of<double>(n), cost = array_of<double>(n);
        auto feasible = array_of<bool>(n);
        auto reason = array_of<std::uint8_t>(n);
        for (std::size_t c = 0; c < n; ++c) {
            const double t_end = evaluator_->end_time(c);
            const sampling::PolyEval lon = evaluator_->longitudinal(c).eval(t_end);
            T.mutable_data()[c] = t_end;
            s.mutable_data()[c] = lon.x;
            v.mutable_data()[c] = lon.dx;
            d.mutable_data()[c] = evaluator_->end_offset(c);
            cost.mutable_data()[c] = evaluator_->cost(c);
            reason.mutable_data()[c] = static_cast<std::uint8_t>(evaluator_->reason(c));
            feasible.mutable_data()[c] = evaluator_->reason(c) == checks::Infeasibility::none;
        }
        py::dict rejections;
        for (std::size_t k = 0; k < checks::kInfeasibilityCount; ++k) {
            if (k != 0)
                rejections[py::str(std::string(
                    checks::to_string(static_cast<checks::Infeasibility>(k))))] = res.rejections[k];
        }
        py::dict out;
        out["sampled"] = res.sampled;
        out["prefiltered"] = res.prefiltered;
        out["evaluated"] = res.evaluated;
        out["feasible"] = res.feasible;
        out["low_velocity_mode"] = res.low_velocity_mode;
        out["rejections"] = rejections;
        out["end_time"] = T;
        out["end_s"] = s;
        out["end_velocity"] = v;
        out["end_offset"] = d;
        out["cost"] = cost;
        out["feasible_mask"] = feasible;
        out["reason"] = reason;
        out["ranking"] = copy_of<std::uint32_t>(res.ranking);
        return out;
    }

    curvilinear::CurvilinearFrame frame_;
    std::unique_ptr<planner::Evaluator> evaluator_;
    double horizon_ = 3.0;
    std::mutex mutex_;
};

}  // namespace

void register_evaluator(py::module_& m) {
    py::class_<PyEvaluator>(m, "Evaluator")
        .def(py::init<const Array&, const std::string&, int, int, int, const std::string&>(),
             py::arg("reference"), py::arg("vehicles"), py::arg("vehicle_type"), py::arg("threads"),
             py::arg("block_size"), py::arg("planner_config"))
        .def("evaluate", &PyEvaluator::evaluate, py::arg("start"), py::arg("end_times"),
             py::arg("end_speeds"), py::arg("end_offsets"), py::arg("desired_speed"))
        .def("trajectory", &PyEvaluator::trajectory, py::arg("candidate"))
        .def_property_readonly("steps", &PyEvaluator::steps);
    py::list names;
    for (std::size_t k = 0; k < checks::kInfeasibilityCount; ++k)
        names.append(std::string(checks::to_string(static_cast<checks::Infeasibility>(k))));
    m.attr("infeasibility_names") = names;
}

}  // namespace frenetix::python

#include "app/calibrate_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/calibration_file.hpp"
#include "app/case_registry.hpp"
#include "app/run_driver.hpp"
#include "calibration/least_squares.hpp"
#include "calibration/root_search.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/plots.hpp"
#include "run/interruption.hpp"
#include "sweep/run_job.hpp"
#include "sweep/run_pool.hpp"
#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_table.hpp"

namespace ecc {

namespace {

namespace fs = std::filesystem;

// A run that did not give its index: the fit cannot go on (exit 3).
struct RunFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};
struct Interrupted {};

std::string number_text(double value) {
    return fmt::format("{}", value); // shortest round trip: the run's --set and its name
}

const CaseDefinition& case_of(const CalibrationMeasurement& m) {
    const CaseDefinition* definition = CaseRegistry::instance().find(m.case_name);
    if (definition == nullptr) {
        throw InputError(fmt::format("{}: [measurement] case '{}': unknown case (ecc_engine "
                                     "--list-cases lists them)",
                                     m.where, m.case_name));
    }
    return *definition;
}

// The keys, indices and, at both bounds, the scene of every measurement at every level,
// checked as `--check` checks a run, before anything is written.
void check_plan(const CalibrationPlan& plan) {
    for (const CalibrationMeasurement& m : plan.measurements) {
        const CaseDefinition& definition = case_of(m);
        if (std::find(definition.indices.begin(), definition.indices.end(), m.index) ==
            definition.indices.end()) {
            throw InputError(
                definition.indices.empty()
                    ? fmt::format("{}: [measurement] case '{}' is not a workability test: it "
                                  "has no index to fit",
                                  m.where, m.case_name)
                    : fmt::format("{}: [measurement] index '{}': case '{}' has none (it has: {})",
                                  m.where, m.index, m.case_name,
                                  fmt::join(definition.indices, ", ")));
        }
        const ParameterSchema schema = definition.parameters();
        for (const CalibrationParameter& p : plan.parameters) {
            if (schema.find(p.key) == nullptr) {
                throw InputError(fmt::format("{}: [parameter] key '{}': case '{}' has no such key",
                                             p.where, p.key, m.case_name));
            }
        }
    }
    for (const CalibrationMeasurement& m : plan.measurements) {
        for (const auto& level_set : plan.levels) {
            for (const bool upper : {false, true}) {
                RunRequest request;
                request.case_name = m.case_name;
                request.assignments = m.assignments;
                request.assignments.insert(request.assignments.end(), level_set.begin(),
                                           level_set.end());
                for (const CalibrationParameter& p : plan.parameters) {
                    request.assignments.push_back(p.key + "=" +
                                                  number_text(upper ? p.upper : p.lower));
                }
                try {
                    check_run(request);
                } catch (const InputError& e) {
                    throw InputError(fmt::format("{}: [measurement] at the {} bounds: {}", m.where,
                                                 upper ? "upper" : "lower", e.what()));
                }
            }
        }
    }
}

// Runs the measurements' cases at parameter vectors and reads their indices. Each run is
// DIR/runs/L<level>-m<measurement>-<key>=<value>...; one that has ended is read, not rerun.
class Evaluator {
public:
    Evaluator(const CalibrationPlan& plan, const CalibrateOptions& options, int cores)
        : plan_(plan), options_(options), cores_(cores) {}

    // indices[point][measurement]
    std::vector<Eigen::VectorXd> indices(int level, const std::vector<Eigen::VectorXd>& points) {
        struct Pending {
            std::size_t point, measurement;
            fs::path dir;
        };
        std::vector<Pending> runs;
        for (std::size_t p = 0; p < points.size(); ++p) {
            for (std::size_t m = 0; m < plan_.measurements.size(); ++m) {
                runs.push_back({p, m, run_dir(level, m, points[p])});
            }
        }
        std::vector<std::size_t> to_run;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const auto same_run = [&](std::size_t j) { return runs[j].dir == runs[i].dir; };
            if (!sweep::run_has_ended(runs[i].dir) &&
                std::none_of(to_run.begin(), to_run.end(), same_run)) { // a point given twice
                to_run.push_back(i);
            }
        }
        const auto [jobs, threads] =
            sweep::choose_layout(options_.jobs, options_.threads, cores_, to_run.size());
        std::vector<sweep::Job> job_list;
        for (const std::size_t i : to_run) {
            sweep::create_run_directory(runs[i].dir);
            job_list.push_back(
                sweep::job_for({plan_.measurements[runs[i].measurement].case_name, std::nullopt,
                                assignments(level, runs[i].measurement, points[runs[i].point]),
                                runs[i].dir, threads}));
        }
        if (!job_list.empty()) {
            spdlog::info("calibrate: level {}: {} runs ({} at a time, {} threads each)", level,
                         job_list.size(), jobs, threads);
        }
        const auto start = std::chrono::steady_clock::now();
        const std::string label = fmt::format("calibrate, level {}", level);
        const auto outcomes = sweep::run_jobs(
            sweep::this_program(), job_list, jobs, std::chrono::seconds(10),
            [&](const std::vector<std::size_t>& running, std::size_t finished) {
                const std::chrono::duration<double> elapsed =
                    std::chrono::steady_clock::now() - start;
                spdlog::info("{}", sweep::progress_line(label, job_list, running, finished, 0,
                                                        elapsed.count()));
            });
        if (interruption_requested()) {
            throw Interrupted{};
        }
        std::vector<Eigen::VectorXd> out(points.size(), Eigen::VectorXd(plan_.measurements.size()));
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const Pending& r = runs[i];
            const auto job = std::find(to_run.begin(), to_run.end(), i);
            std::optional<int> exit_status;
            if (job != to_run.end()) {
                exit_status = outcomes[static_cast<std::size_t>(job - to_run.begin())]->exit_status;
            }
            const sweep::Row row =
                sweep::read_row({r.dir.filename().string(), {}}, r.dir, exit_status);
            const std::string& index = plan_.measurements[r.measurement].index;
            const auto found = row.indices.find(index);
            nlohmann::json entry = {{"level", level},
                                    {"measurement", r.measurement},
                                    {"parameters", parameters_json(points[r.point])},
                                    {"run", fs::relative(r.dir, options_.out_dir).string()},
                                    {"status", row.status}};
            if (row.status != "ok" || found == row.indices.end() || !found->second) {
                entry["index"] = nullptr;
                evaluations_.push_back(entry);
                throw RunFailed(fmt::format("run {} ended '{}' without {}: the fit cannot go on",
                                            r.dir.string(), row.status, index));
            }
            entry["index"] = *found->second;
            evaluations_.push_back(entry);
            out[r.point][static_cast<Eigen::Index>(r.measurement)] = *found->second;
        }
        return out;
    }

    // The scaled residuals (index - measured) / uncertainty at each point.
    std::vector<Eigen::VectorXd> residuals(int level, const std::vector<Eigen::VectorXd>& points) {
        std::vector<Eigen::VectorXd> out = indices(level, points);
        for (Eigen::VectorXd& r : out) {
            for (std::size_t m = 0; m < plan_.measurements.size(); ++m) {
                const auto& measurement = plan_.measurements[m];
                const auto i = static_cast<Eigen::Index>(m);
                r[i] = (r[i] - measurement.value) / measurement.uncertainty;
            }
        }
        return out;
    }

    nlohmann::json parameters_json(const Eigen::VectorXd& point) const {
        nlohmann::json j = nlohmann::json::object();
        for (std::size_t k = 0; k < plan_.parameters.size(); ++k) {
            j[plan_.parameters[k].key] = point[static_cast<Eigen::Index>(k)];
        }
        return j;
    }

    const nlohmann::json& evaluations() const { return evaluations_; }

private:
    std::vector<std::string> assignments(int level, std::size_t m,
                                         const Eigen::VectorXd& point) const {
        std::vector<std::string> out = plan_.measurements[m].assignments;
        const auto& level_set = plan_.levels[static_cast<std::size_t>(level)];
        out.insert(out.end(), level_set.begin(), level_set.end());
        for (std::size_t k = 0; k < plan_.parameters.size(); ++k) {
            out.push_back(plan_.parameters[k].key + "=" +
                          number_text(point[static_cast<Eigen::Index>(k)]));
        }
        return out;
    }

    fs::path run_dir(int level, std::size_t m, const Eigen::VectorXd& point) const {
        std::vector<sweep::Variable> values;
        for (std::size_t k = 0; k < plan_.parameters.size(); ++k) {
            values.push_back(
                {plan_.parameters[k].key, {number_text(point[static_cast<Eigen::Index>(k)])}});
        }
        const std::string name = sweep::make_points(values, false).front().name; // 000-key=value
        return options_.out_dir / "runs" /
               fmt::format("L{}-m{}-{}{}", level, m, plan_.measurements[m].case_name,
                           name.substr(name.find('-')));
    }

    const CalibrationPlan& plan_;
    const CalibrateOptions& options_;
    int cores_;
    nlohmann::json evaluations_ = nlohmann::json::array();
};

// The first guess of parameter k: its start, else an exact solution's value for a
// measurement (clipped into the bounds), else the bounds' geometric (or plain) mean.
double first_guess(const CalibrationPlan& plan, std::size_t k) {
    const CalibrationParameter& p = plan.parameters[k];
    if (p.start) {
        return *p.start;
    }
    for (const CalibrationMeasurement& m : plan.measurements) {
        const CaseDefinition& definition = case_of(m);
        if (!definition.first_guess) {
            continue;
        }
        Config config(m.case_name, definition.parameters());
        for (const std::string& a : m.assignments) {
            config.apply_assignment(a);
        }
        if (const auto guess = definition.first_guess(config, m.index, p.key, m.value)) {
            const double margin = 0.01 * (p.upper - p.lower);
            return std::clamp(*guess, p.lower + margin, p.upper - margin);
        }
    }
    return p.lower > 0 ? std::sqrt(p.lower * p.upper) : (p.lower + p.upper) / 2;
}

struct LevelFit {
    Eigen::VectorXd p;
    Eigen::VectorXd r;        // scaled residuals at p
    Eigen::MatrixXd jacobian; // d index / d p, index units
    Eigen::VectorXd standard_error;
    bool converged = false;
    std::string stop;
};

// The largest |scaled residual| of a fit. (A loop: Eigen's reduction, inlined here with
// AVX-512, trips GCC 12's false -Wmaybe-uninitialized in avx512fintrin.h.)
double largest_miss(const LevelFit& fit) {
    double largest = 0;
    for (Eigen::Index i = 0; i < fit.r.size(); ++i) {
        largest = std::max(largest, std::abs(fit.r[i]));
    }
    return largest;
}

[[noreturn]] void out_of_reach(const CalibrationPlan& plan, double i_lower, double i_upper,
                               int level) {
    const CalibrationMeasurement& m = plan.measurements.front();
    const CalibrationParameter& p = plan.parameters.front();
    const bool lower_nearer = std::abs(i_lower - m.value) < std::abs(i_upper - m.value);
    throw InputError(fmt::format(
        "{}: [measurement] {} {} = {}: out of the reach of the bounds at level {}: {} = {} "
        "gives {}, {} = {} gives {}; it lies beyond the {} bound",
        m.where, m.case_name, m.index, m.value, level, p.key, p.lower, i_lower, p.key, p.upper,
        i_upper, lower_nearer ? "lower" : "upper"));
}

// One parameter, one measurement: the bracketed root (calibration/root_search.hpp).
LevelFit fit_root(Evaluator& evaluator, const CalibrationPlan& plan, int level,
                  std::optional<LevelFit> coarser, int per_round) {
    const CalibrationParameter& p = plan.parameters.front();
    const double sigma = plan.measurements.front().uncertainty;
    auto evaluate = [&](const std::vector<double>& values) {
        std::vector<Eigen::VectorXd> points;
        for (const double v : values) {
            points.push_back(Eigen::VectorXd::Constant(1, v));
        }
        std::vector<double> out;
        for (const Eigen::VectorXd& r : evaluator.residuals(level, points)) {
            out.push_back(r[0]);
        }
        return out;
    };
    std::vector<double> first;
    if (!coarser) {
        first = {p.lower, p.upper, first_guess(plan, 0)};
    } else { // around the coarser fit
        const double c = coarser->p[0], w = 0.2 * std::abs(c);
        first = {std::max(p.lower, c - w), c, std::min(p.upper, c + w)};
    }
    std::vector<calibration::Sample> samples;
    const std::vector<double> r_first = evaluate(first);
    for (std::size_t i = 0; i < first.size(); ++i) {
        samples.push_back({first[i], r_first[i]});
    }
    calibration::Sample a, b;
    if (!calibration::find_bracket(samples, a, b)) {
        const std::vector<double> bounds = {p.lower, p.upper};
        const std::vector<double> r_bounds = evaluate(bounds); // read back if already run
        if (r_bounds[0] * r_bounds[1] > 0) {
            const double m = plan.measurements.front().value;
            out_of_reach(plan, m + sigma * r_bounds[0], m + sigma * r_bounds[1], level);
        }
        samples.push_back({p.lower, r_bounds[0]});
        samples.push_back({p.upper, r_bounds[1]});
    }
    const calibration::RootResult root = calibration::refine_root(
        evaluate, samples, per_round, plan.tolerance, plan.max_evaluations);
    LevelFit fit;
    fit.p = Eigen::VectorXd::Constant(1, root.best.p);
    fit.r = Eigen::VectorXd::Constant(1, root.best.r);
    fit.jacobian = Eigen::MatrixXd::Constant(1, 1, root.slope * sigma);
    fit.standard_error = Eigen::VectorXd::Constant(
        1, root.slope != 0 ? 1 / std::abs(root.slope) : std::numeric_limits<double>::infinity());
    fit.converged = root.converged;
    fit.stop = root.stop;
    return fit;
}

// Several parameters or measurements: bounded Levenberg-Marquardt.
LevelFit fit_least_squares(Evaluator& evaluator, const CalibrationPlan& plan, int level,
                           std::optional<LevelFit> coarser) {
    const auto n = static_cast<Eigen::Index>(plan.parameters.size());
    Eigen::VectorXd lower(n), upper(n), start(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        lower[k] = plan.parameters[static_cast<std::size_t>(k)].lower;
        upper[k] = plan.parameters[static_cast<std::size_t>(k)].upper;
        start[k] = coarser ? coarser->p[k] : first_guess(plan, static_cast<std::size_t>(k));
    }
    const auto result = calibration::bounded_least_squares(
        [&](const std::vector<Eigen::VectorXd>& points) {
            return evaluator.residuals(level, points);
        },
        start, lower, upper, plan.tolerance, 0.02, plan.max_evaluations);
    LevelFit fit{result.p,         result.r,   result.jacobian, result.standard_error,
                 result.converged, result.stop};
    for (std::size_t m = 0; m < plan.measurements.size(); ++m) { // into index units
        fit.jacobian.row(static_cast<Eigen::Index>(m)) *= plan.measurements[m].uncertainty;
    }
    return fit;
}

nlohmann::json to_json(const CalibrationPlan& plan, const std::vector<LevelFit>& fits,
                       const Evaluator& evaluator, const std::string& method,
                       const std::string& status) {
    nlohmann::json j;
    j["status"] = status;
    j["method"] = method;
    const LevelFit* last = fits.empty() ? nullptr : &fits.back();
    const auto k_of = [](std::size_t k) { return static_cast<Eigen::Index>(k); };
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
        const CalibrationParameter& p = plan.parameters[k];
        nlohmann::json e = {{"key", p.key}, {"lower", p.lower}, {"upper", p.upper}};
        e["start"] = first_guess(plan, k);
        e["value"] = last ? nlohmann::json(last->p[k_of(k)]) : nlohmann::json();
        e["standard_error"] = last && std::isfinite(last->standard_error[k_of(k)])
                                  ? nlohmann::json(last->standard_error[k_of(k)])
                                  : nlohmann::json();
        parameters.push_back(e);
    }
    j["parameters"] = parameters;
    nlohmann::json measurements = nlohmann::json::array();
    for (std::size_t m = 0; m < plan.measurements.size(); ++m) {
        const CalibrationMeasurement& me = plan.measurements[m];
        nlohmann::json e = {{"case", me.case_name},
                            {"index", me.index},
                            {"value", me.value},
                            {"uncertainty", me.uncertainty},
                            {"set", me.assignments}};
        if (last) {
            const double scaled = last->r[k_of(m)];
            e["fitted"] = me.value + scaled * me.uncertainty;
            e["residual"] = scaled * me.uncertainty;
            e["scaled_residual"] = scaled;
        }
        measurements.push_back(e);
    }
    j["measurements"] = measurements;
    nlohmann::json jacobian = nlohmann::json::array();
    if (last) {
        for (Eigen::Index m = 0; m < last->jacobian.rows(); ++m) {
            nlohmann::json row = nlohmann::json::array();
            for (Eigen::Index k = 0; k < last->jacobian.cols(); ++k) {
                row.push_back(last->jacobian(m, k));
            }
            jacobian.push_back(row);
        }
    }
    j["jacobian"] = jacobian; // d index_m / d parameter_k at the fit, index units
    nlohmann::json levels = nlohmann::json::array();
    for (std::size_t l = 0; l < fits.size(); ++l) {
        nlohmann::json values = nlohmann::json::object();
        for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
            values[plan.parameters[k].key] = fits[l].p[k_of(k)];
        }
        levels.push_back({{"set", plan.levels[l]},
                          {"values", values},
                          {"converged", fits[l].converged},
                          {"stop", fits[l].stop}});
    }
    j["levels"] = levels;
    j["evaluations"] = evaluator.evaluations();
    return j;
}

} // namespace

int run_calibrate_command(const CalibrateOptions& options) {
    const CalibrationPlan plan = read_calibration_file(options.file);
    check_plan(plan);
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const bool root = plan.parameters.size() == 1 && plan.measurements.size() == 1;
    const std::string method = root ? "bracketed root" : "bounded Levenberg-Marquardt";
    spdlog::info("calibrate {}: {} parameter(s), {} measurement(s), {} level(s), {}",
                 options.file.string(), plan.parameters.size(), plan.measurements.size(),
                 plan.levels.size(), method);

    Evaluator evaluator(plan, options, cores);
    std::vector<LevelFit> fits;
    std::string status = "converged";
    int exit_status = 0;
    clear_interruption();
    const InterruptionHandlers interruption_handlers;
    try {
        for (int level = 0; level < static_cast<int>(plan.levels.size()); ++level) {
            const std::optional<LevelFit> coarser =
                fits.empty() ? std::nullopt : std::optional<LevelFit>(fits.back());
            fits.push_back(
                root ? fit_root(evaluator, plan, level, coarser,
                                sweep::choose_layout(options.jobs, options.threads, cores,
                                                     std::numeric_limits<std::size_t>::max())
                                    .jobs)
                     : fit_least_squares(evaluator, plan, level, coarser));
            spdlog::info("calibrate: level {}: {} ({})", level,
                         evaluator.parameters_json(fits.back().p).dump(), fits.back().stop);
            if (!fits.back().converged) {
                status = "not converged: " + fits.back().stop;
                exit_status = exit_unstable;
            }
        }
    } catch (const RunFailed& e) {
        spdlog::error("calibrate: {}", e.what());
        status = std::string("failed: ") + e.what();
        exit_status = exit_unstable;
    } catch (const Interrupted&) {
        spdlog::warn("calibrate: interrupted; the same command continues from the runs made");
        status = "interrupted";
        exit_status = exit_interrupted;
    }
    // A fit that sits on a bound and misses a measurement by more than its uncertainty: the
    // measurements lie beyond the bounds' reach.
    std::optional<std::string> beyond;
    if (!fits.empty() && largest_miss(fits.back()) > 1) {
        for (std::size_t k = 0; k < plan.parameters.size() && !beyond; ++k) {
            const CalibrationParameter& p = plan.parameters[k];
            const double value = fits.back().p[static_cast<Eigen::Index>(k)];
            if (value <= p.lower || value >= p.upper) {
                beyond = fmt::format("{}: [parameter] {}: out of the reach of the bounds: the fit "
                                     "sits on the {} bound ({}) and misses a measurement by {:.3g} "
                                     "uncertainties",
                                     p.where, p.key, value <= p.lower ? "lower" : "upper", value,
                                     largest_miss(fits.back()));
                status = "out of reach: " + *beyond;
            }
        }
    }
    write_file_atomically(options.out_dir / "calibration.json",
                          to_json(plan, fits, evaluator, method, status).dump(2) + "\n");
    if (!fits.empty()) {
        draw_plots("plot_calibration.py", options.out_dir); // calibration.png
    }
    if (beyond) {
        throw InputError(*beyond);
    }
    spdlog::info("calibrate: {}; {}", status, (options.out_dir / "calibration.json").string());
    return exit_status;
}

} // namespace ecc

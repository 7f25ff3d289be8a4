#include "io/CsvColumns.hpp"
#include "motion/MotionLaw.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace mps {

namespace {

//- Velocity from a table: CSV columns time, ux, uy (, uz), linear in time between rows, at rest
//  before the first and after the last row. The displacement is the exact integral of that
//  piecewise-linear velocity (trapezoidal rule per interval, exact for linear segments).
template <int Dim>
class TableMotion final : public MotionLaw<Dim> {
public:
    TableMotion(const Dictionary& dict, const MotionContext& context)
        : file_(dict.get<std::string>("file")) {
        std::vector<std::string> wanted{"time", "ux", "uy"};
        if (Dim == 3) {
            wanted.push_back("uz");
        }
        const auto path = context.caseDir / file_;
        const auto columns = readCsvColumns(dict, "file", path, wanted, "motion table");
        time_ = columns.values[0];
        if (time_.size() < 2) {
            dict.fail("file",
                      fmt::format("{}: needs at least two rows (time, velocity)", path.string()));
        }
        for (std::size_t k = 1; k < time_.size(); ++k) {
            if (!(time_[k] > time_[k - 1])) {
                dict.fail("file",
                          fmt::format("{}:{}: time {} is not after the previous row's {}: "
                                      "times must increase",
                                      path.string(), columns.lines[k], time_[k], time_[k - 1]));
            }
        }
        for (std::size_t k = 0; k < time_.size(); ++k) {
            Vector<Dim> v;
            for (int d = 0; d < Dim; ++d) {
                v[d] = columns.values[static_cast<std::size_t>(d) + 1][k];
            }
            velocity_.push_back(v);
        }
        displacement_.push_back(Vector<Dim>::Zero());
        for (std::size_t k = 1; k < time_.size(); ++k) {
            displacement_.push_back(displacement_.back() + 0.5 * (time_[k] - time_[k - 1]) *
                                                               (velocity_[k] + velocity_[k - 1]));
        }
    }

    Vector<Dim> displacement(double t) const override {
        if (t <= time_.front()) {
            return Vector<Dim>::Zero();
        }
        if (t >= time_.back()) {
            return displacement_.back();
        }
        const std::size_t k = interval(t);
        const double h = t - time_[k];
        // Integral of the linear velocity from time_[k] to t.
        return displacement_[k] + h * velocity_[k] + 0.5 * h * h * slope(k);
    }

    Vector<Dim> velocity(double t) const override {
        if (t < time_.front() || t > time_.back()) {
            return Vector<Dim>::Zero();
        }
        const std::size_t k = std::min(interval(t), time_.size() - 2);
        return velocity_[k] + (t - time_[k]) * slope(k);
    }

    std::string describe() const override {
        return fmt::format("table: {} rows of {} from t = {} s to {} s", time_.size(), file_,
                           time_.front(), time_.back());
    }

private:
    //- k with time_[k] <= t < time_[k+1].
    std::size_t interval(double t) const {
        const auto it = std::upper_bound(time_.begin(), time_.end(), t);
        return static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - time_.begin() - 1, 0));
    }
    Vector<Dim> slope(std::size_t k) const {
        return (velocity_[k + 1] - velocity_[k]) / (time_[k + 1] - time_[k]);
    }

    std::string file_;
    std::vector<double> time_;
    std::vector<Vector<Dim>> velocity_;
    std::vector<Vector<Dim>> displacement_; // at each row's time
};

template <int Dim>
std::unique_ptr<MotionLaw<Dim>> make(const Dictionary& dict, const MotionContext& context) {
    return std::make_unique<TableMotion<Dim>>(dict, context);
}

constexpr const char* description = "velocity table: CSV columns time, ux, uy (, uz) (file)";
RegisterModel<MotionLaw<2>::Registry> table2{{"table", {}, description, make<2>}};
RegisterModel<MotionLaw<3>::Registry> table3{{"table", {}, description, make<3>}};

} // namespace

} // namespace mps

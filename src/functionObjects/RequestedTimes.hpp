#pragma once

#include <limits>
#include <string>
#include <vector>

namespace mps {

class Dictionary;

//- The optional `times` list of a function object that evaluates at chosen times only
//  (profileError, fieldSnapshot). An execution at time t is due when |t - t_k| <= 1e-9 max(1,
//  |t_k|) for a requested t_k not yet evaluated (the solver lands on its write times within the
//  same tolerance); without `times` every execution is due. The destructor warns about
//  requested times inside the executed range that no execution matched.
class RequestedTimes {
public:
    //- Reads `times` of dict; `owner` names the object in messages ("'surface06'
    //  (profileError)").
    RequestedTimes(const Dictionary& dict, std::string owner);
    ~RequestedTimes();

    RequestedTimes(const RequestedTimes&) = delete;
    RequestedTimes& operator=(const RequestedTimes&) = delete;

    //- Is the execution at `time` due? Marks the requested times it matches.
    bool due(double time);

    bool everyExecution() const { return times_.empty(); }
    const std::vector<double>& times() const { return times_; }
    //- A '#' comment line for a table: when the object evaluates.
    std::string describe() const;

    //- Does an execution at `time` match the requested time (|time - t| <= 1e-9 max(1, |t|))?
    static bool matches(double time, double requested);

private:
    std::string owner_;
    std::vector<double> times_; // sorted; empty: every execution
    std::vector<char> done_;    // done_[k]: times_[k] was evaluated
    double firstTime_ = std::numeric_limits<double>::infinity(); // range of executed times
    double lastTime_ = -std::numeric_limits<double>::infinity();
};

} // namespace mps

#pragma once

namespace mps {

//- The first-order (KdV) solitary wave of the seed's eqs (34)-(36) at t = 0, for the initial
//  condition of the run-up case (docs/motion.md, "Solitary wave"):
//      eta(x) = A sech^2((x - x0)/l),  l = (4 D^3 / (3 A))^(1/2),  V = sqrt(g D) (1 + A/(2 D)),
//  with the velocity of a permanent wave of that shape (derived from mass conservation in the
//  frame of the wave, depth-uniform to first order):
//      u = V eta / (D + eta),   w = -z du/dx,   du/dx = V D / (D + eta)^2 deta/dx,
//  z the height above the bed (w = 0 on the bed, du/dx + dw/dz = 0 exactly).
class SolitaryWave {
public:
    //- Throws mps::Error unless 0 < A <= 0.78 D (McCowan's breaking limit) and D, g > 0.
    SolitaryWave(double amplitude, double depth, double crest, double gravity);

    double amplitude() const { return amplitude_; }
    double depth() const { return depth_; }
    double crest() const { return crest_; }
    //- l of eq (35) and V of eq (36).
    double length() const { return length_; }
    double speed() const { return speed_; }

    //- Surface elevation above the still water at x (eq 34, t = 0).
    double elevation(double x) const;
    double elevationSlope(double x) const;
    //- Horizontal and vertical velocity at x, height z above the bed.
    double horizontalVelocity(double x) const;
    double verticalVelocity(double x, double z) const;

    //- McCowan (1894): a solitary wave breaks above A = 0.78 D.
    static constexpr double breakingRatio = 0.78;

private:
    double amplitude_;
    double depth_;
    double crest_;
    double length_;
    double speed_;
};

} // namespace mps

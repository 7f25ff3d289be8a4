#pragma once

#include "case/MpsSchemes.hpp"
#include "generation/FluidRegion.hpp"
#include "generation/InitialSurface.hpp"
#include "generation/LatticeBox.hpp"
#include "motion/TaylorGreenVortex.hpp"
#include "neighbourSearch/Periodicity.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/TransportProperties.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mps {

//- Builds the initial particles of a case from system/generateParticlesDict.yaml: a tank with
//  wall and dummy layers and fluid regions on one global lattice of spacing l0.
//
//  Everything is read and checked in the constructor (nothing is written by this class), so an
//  application can stop on bad input before it writes anything.
template <int Dim>
class ParticleGenerator {
public:
    enum class InitialPressure { zero, hydrostatic };

    struct Tank {
        Vector<Dim> min;     // inner corner: the walls' fluid-side faces
        Vector<Dim> max;     // inner opposite corner; the side walls end at max's last coordinate
        bool openTop = true; // no wall across the top (last axis)
        int wallLayers = 2;
        int dummyLayers = 0;
        LatticeBox<Dim> interior; // interior cells, relative to min (hexagonal: a cell box
                                  // holding them, filtered by insideTank)
        //- Axes without walls, repeating over [min, max) (`periodic`, TankPeriodicity.hpp).
        Periodicity periodicity;
    };

    struct FluidBlock {
        std::string name;
        std::string location; // file:line:col of the block, for messages
        std::unique_ptr<FluidRegion<Dim>> region;
        Vector<Dim> velocity;
        InitialPressure pressure = InitialPressure::hydrostatic;
        //- A wave on the block (`solitaryWave` or `standingWave`, InitialSurface.hpp), or none.
        std::shared_ptr<const InitialSurface> wave;
        //- A Taylor-Green vortex in the block (`taylorGreen`), or none: its velocity and
        //  pressure are added to the block's.
        std::optional<TaylorGreenVortex> vortex;
    };

    //- A prescribed moving body (moved by constant/dynamicMotion.yaml): the lattice cells inside
    //  its region, wallLayers deep as movingBody particles, the next dummyLayers as dummies,
    //  hollow beyond (no fluid particle ever sees deeper cells). Fluid cells inside it are left
    //  empty.
    struct Body {
        std::string name;
        std::string location;
        std::unique_ptr<FluidRegion<Dim>> region;
        int wallLayers = 2;
        int dummyLayers = 0;
        bool moving = true; // false: a fixed solid (`solids`: a ramp, a step), wall particles
    };

    ParticleGenerator(const Dictionary& dict, const MpsSchemes<Dim>& schemes,
                      const TransportProperties<Dim>& transport);

    //- The particles, fluid first, then walls and dummies. Throws Error on overlapping blocks
    //  or a block with no particle.
    ParticleSet<Dim> generate() const;

    //- The tank's wall and dummy particles with every interior cell filled with fluid: the
    //  reference for checking that the wall and dummy layers complete every neighbourhood.
    ParticleSet<Dim> filledTank() const;

    //- The size of the case before anything is allocated (from the dictionary alone).
    struct SizeEstimate {
        double fluid = 0.0;    // at most: the fluid blocks' bounding boxes, clipped to the tank
        double solid = 0.0;    // the tank's wall and dummy sites
        double fullTank = 0.0; // the tank filled with fluid: the wall check's set (the peak)
        double particles() const { return fluid + solid; }
    };
    SizeEstimate estimateSize() const;

    const Tank& tank() const { return tank_; }
    const std::vector<FluidBlock>& blocks() const { return blocks_; }
    const std::vector<Body>& bodies() const { return bodies_; }

private:
    //- Square: min + (c + 1/2) l0. Hexagonal (2D): row c[1] at min_y + l0/2 + c[1] h
    //  (h = sqrt(3)/2 l0), x = min_x + (c[0] + 1/2) l0, shifted by l0/2 on odd rows.
    Vector<Dim> cellCentre(const typename LatticeBox<Dim>::Cell& c) const;
    //- Is the cell's centre inside the tank (closed box)? Always on the square lattice, whose
    //  interior box is exact.
    bool insideTank(const typename LatticeBox<Dim>::Cell& c) const;
    //- Half the distance between rows: the top face of a fluid block's highest row lies this far
    //  above its centres.
    double halfRowPitch() const;
    //- Is x fluid of the block (inside its region, or under its wave's surface)?
    static bool holds(const FluidBlock& block, const Vector<Dim>& x);
    //- Append the wall and dummy layers around the tank interior.
    void addWalls(ParticleSet<Dim>& set) const;
    //- The cells of the interior with its wall and dummy layers (none above an open top, none
    //  at a periodic axis' ends).
    LatticeBox<Dim> outerBox() const;
    //- Fail at dict's min or max when the region leaves the tank.
    void checkInsideTank(const Dictionary& dict, const FluidRegion<Dim>& region,
                         const std::string& what, const std::string& name) const;
    //- Read `bodies` and `solids` (name -> region and layers), checked against the tank.
    void readBodies(const Dictionary& dict);
    //- Append the bodies' particles and the "body" field (only when there are bodies).
    void addBodies(ParticleSet<Dim>& set) const;
    //- Is the cell inside one of the bodies?
    bool inBody(const typename LatticeBox<Dim>::Cell& c) const;
    //- Chebyshev distance (in cells) from c to the nearest cell outside the region, if it is
    //  at most `limit`; limit + 1 otherwise.
    //  A fixed solid continues into the tank's walls (its depth counts from the water side).
    long depthInside(const Body& body, const typename LatticeBox<Dim>::Cell& c, long limit) const;

    double spacing_;
    Lattice lattice_;
    Tank tank_;
    std::vector<FluidBlock> blocks_;
    std::vector<Body> bodies_;
    TransportProperties<Dim> transport_;
};

} // namespace mps

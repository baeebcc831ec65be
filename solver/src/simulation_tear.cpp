// Simulation's side of tearing (src/tearing.h): the torn model, its plan and the solver
// reloaded with the state carried over.
#include <exception>
#include <new>
#include <string>

#include "drape/out_of_memory.h"
#include "drape/simulation.h"
#include "tearing.h"

namespace drape {

void Simulation::rebuild_topology() {
    coloring_ = color_constraints(model_);
    replan_topology();
}

void Simulation::replan_topology() {
    max_valence_ = drape::max_valence(model_);
    plan_ = make_plan(model_, coloring_, plan_.mode, hybrid_fraction_, tile_size_);
    ++topology_version_;
}

void Simulation::find_tear() {
    TearResult torn = tear_cloth(model_, positions(), params_.tear_strain);
    if (torn.splits > 0) pending_tear_.reset(new TearResult(std::move(torn)));
}

// The solver is loaded with the torn cloth as a backend switch loads a new solver: the state
// (positions, velocities and inverse masses, the held particle's included) is read out, carried
// to the new particles and set back, so a particle keeps its bits and its copies get them. The
// solver is told which particles the tear touched, so it may carry the rest (Solver::load_torn).
Status Simulation::apply_tear() {
    if (!pending_tear_) return Status::success();
    std::unique_ptr<TearResult> torn = std::move(pending_tear_);
    try {
        ParticleState state = solver_->get_state();
        state.x = carry(state.x, *torn);
        state.v = carry(state.v, *torn);
        state.inv_mass = carry_inverse_masses(state.inv_mass, *torn);
        state.tether_reach.clear();  // the tethers are repaired and fitted to the torn cloth
        inv_mass_ = carry_inverse_masses(inv_mass_, *torn);
        free_mass_ = carry_inverse_masses(free_mass_, *torn);
        if (grabbed_ >= 0) held_mass_ *= static_cast<float>(torn->copies[grabbed_]);  // it keeps its index
        if (!untorn_) untorn_.reset(new ClothModel(std::move(model_)));
        coloring_ = carry_coloring(coloring_, *torn);  // what the cut changed, not a new coloring
        model_ = std::move(torn->model);
        if (coloring_.num_colors == 0) rebuild_topology();
        else replan_topology();
        solver_->load_torn(model_, plan_, params_, state, torn->source, torn->changed);
        solver_->set_inputs(inputs_);
    } catch (const std::bad_alloc&) {
        throw OutOfMemory(out_of_memory_message(model_.num_particles(), model_.num_constraints()));
    } catch (const std::exception& e) {  // e.g. a GPU out of memory
        return Status::failure("the " + solver_->info().name + " backend could not take the torn cloth at frame " +
                               std::to_string(frame_) + ": " + e.what());
    }
    torn_particles_ += torn->splits;
    return Status::success();
}

}  // namespace drape

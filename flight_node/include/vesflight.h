/*
 * vesflight.h -- the vesvision flight-software C API (the seed's Table 2, VESVISION-v2).
 *
 * A flight algorithm is plain C99 code that includes this header, defines the two entry points
 * below (and, to survive a checkpoint/restore of a run, the optional state hook) and talks to
 * the simulated E-sail only through these functions. The same algorithm runs
 *   - in flight_node, a separate process that exchanges Sensors/Actuators with sim_node over DDS
 *     (lock-step or real time), built in or loaded with `flight_node --algorithm libmy.so`;
 *   - in-process inside sim_node (`--pacing free`), with bitwise identical commands.
 * See docs/flight_api.md.
 *
 * Conventions
 *   - Frame: Sun-spacecraft coordinates: origin at the spacecraft's centre of mass, +x from the
 *     Sun through the spacecraft (the nominal solar wind flows along +x), +z ecliptic north,
 *     +y = z x x. Units: SI (s, m, m/s, N, V, A, Ohm, 1/m^3).
 *   - Tether index w: 0 .. Nw-1 (ves_get_tether_count()). Auxiliary tether w links the Remote
 *     Units of tethers w and (w+1) mod Nw; extra tether w hangs outward from Remote Unit w.
 *   - get_* read the latest Sensors sample (the one of the current tick t_k). A bad tether
 *     index, or a call outside flight_init()/flight_step(), returns NaN (double getters) or an
 *     error code (int getters) and writes NaN into output arguments.
 *   - set_*, change_* and write_message append a command to this tick's Actuators, in call
 *     order; the simulator applies them at t_k, in that order. Commands hold until changed.
 *     Arguments are never trusted: NaN or infinite values, NULL pointers and bad indices are
 *     rejected with a negative code below and nothing is commanded.
 *   - The simulator is the authority on hardware: it clamps every command again to the
 *     limits it published (they are the same limits the API clamps with here).
 *   - Not thread-safe: call the API only from the thread running flight_step().
 */
#ifndef VESFLIGHT_H
#define VESFLIGHT_H

#include <stddef.h> /* size_t */

#ifdef __cplusplus
extern "C" {
#endif

/* ---- return codes ------------------------------------------------------------------------- */
#define VES_OK 0        /* success, value accepted unchanged */
#define VES_CLAMPED 1   /* value too large (or out of range): the closest allowed was set */
#define VES_TOO_SMALL 2 /* set_resistance only: value too small, the closest was set */
#define VES_EINVAL (-1) /* NaN/infinite argument or NULL pointer: nothing was set */
#define VES_EINDEX (-2) /* tether index w outside 0..Nw-1: nothing was set */
/* Not available: no aux/extra tethers in this rig, or called outside the entry points. */
#define VES_EUNAVAIL (-3)

/* ---- API version ----------------------------------------------------------------------------
 * The version of this API. An algorithm built as a shared library may export
 *     int flight_api_version(void) { return VES_FLIGHT_API_VERSION; }
 * (the template algorithm does): flight_node and sim_node then refuse, with a message naming
 * both versions, a library built against another version of this header. Raised whenever a
 * change of this header or of its semantics breaks algorithms built against the old one. */
#define VES_FLIGHT_API_VERSION 1

/* Optional in a shared library: returns VES_FLIGHT_API_VERSION of the header it was built with. */
int flight_api_version(void);

/* ---- entry points the user's algorithm defines ---------------------------------------------- */

/* Called once, just before the first flight_step() of a run, with the first Sensors sample
 * (tick 0, or the first tick the node sees) and the hardware limits already available: every
 * get_* works here and commands issued here go out with that first tick's commands. Must
 * (re)initialise all of the algorithm's state: a new simulation run calls it again.
 * Optional in a shared library (flight_node --algorithm); a built-in algorithm defines it. */
void flight_init(void);

/* Called every dt_flightalgo seconds of simulated time (tick k at t_k = k * dt_flightalgo).
 * Read sensors with get_*, command with set_*. Must return promptly (in lock-step the
 * simulation waits for it; in real time a late step delays the commands). Required. */
void flight_step(void);

/* ---- optional state hook: checkpoint/restore of a run -----------------------------------------
 * A simulation run can be checkpointed and restored later (in another process); the restored
 * run gives bitwise the same outputs as an uninterrupted one only if the algorithm's state comes
 * back too. An algorithm that keeps state between steps (static variables) therefore defines
 * all three functions below, or none: then a restored run calls flight_init() again and
 * continues with a freshly initialised algorithm. Defining only some is an error
 * (flight_node --algorithm names what is missing).
 * What to save: every static variable that influences future commands (filters, phases,
 * flags, captured targets, ...), with a small magic/version header so restore can recognise
 * its own bytes. The bytes are opaque to the simulator and stay on this kind of machine.
 * They are called between steps (never during flight_init()/flight_step()): get_* return NaN
 * or VES_EUNAVAIL there and nothing can be commanded. */

/* Number of bytes flight_state_save() needs now (may depend on the state, e.g. on Nw). */
size_t flight_state_size(void);

/* Writes the state into buf (size = flight_state_size()). Returns 0, or a negative error code
 * (e.g. size too small); the state itself is left unchanged. */
int flight_state_save(void* buf, size_t size);

/* Replaces the state with one written by flight_state_save() (possibly of another process):
 * afterwards flight_step() continues exactly where the saved run would have. Returns 0, or a
 * negative error code if the bytes are not a state it understands (wrong size, magic or
 * version); then nothing is changed. flight_init() is not called after a restore. */
int flight_state_restore(const void* buf, size_t size);

/* ---- time and sensors -------------------------------------------------------------------- */

/* Spacecraft time of the current tick [s] since the start of the simulation. */
double get_time(void);

/* Potential drop over the control resistor (potentiometer) of tether w [V]. */
double get_potdrop(int w);

/* Spacecraft (electron gun anode) potential estimate from the electron detector [V]. */
double get_scpot(void);

/* Unit vector from the spacecraft to the tip (Remote Unit) of tether w, Sun-spacecraft frame,
 * from the camera system. Returns VES_OK, VES_EINDEX or VES_EUNAVAIL (outputs set to NaN), or
 * VES_EINVAL if a pointer is NULL. */
int get_tether_tip_direction(int w, double* ux, double* uy, double* uz);

/* Unit vector along the root of tether w (leaving the spacecraft), Sun-spacecraft frame, from
 * the camera system. Return codes as get_tether_tip_direction. */
int get_tether_root_direction(int w, double* ux, double* uy, double* uz);

/* Tension of tether w at its root [N]. */
double get_tension(int w);

/* Solar wind (plasma) density estimate from the electron detector [1/m^3]. */
double get_plasma_density(void);

/* Solar wind from the ion detector: density n [1/m^3] and velocity (vx, vy, vz) [m/s] in the
 * Sun-spacecraft frame. Return codes as get_tether_tip_direction. */
int get_solar_wind(double* n, double* vx, double* vy, double* vz);

/* Estimated length of tether w remaining on its reel [m]. */
double get_tether_remaining_length(int w);

/* Estimated length of extra tether w remaining on its reel [m]; NaN without extra tethers. */
double get_extratether_remaining_length(int w);

/* Estimated deployed length of tether w [m]. */
double get_tether_outlet_length(int w);

/* Estimated deployed length of extra tether w [m]; NaN without extra tethers. */
double get_extratether_outlet_length(int w);

/* If the reel of tether w executes a speed or length change command (reel mode 3 or 4), its
 * estimated completion time [s] from now; otherwise 0.0. */
double get_reel_command_timeremain(int w);

/* ---- electron gun and potentiometers ------------------------------------------------------- */

/* Set the electron gun current *I [A] and voltage *V [V]. Returns VES_OK (0) on success,
 * VES_CLAMPED (1) if one or both values were too large or too small: the closest approximation
 * is set, the voltage first (0 <= V <= gun_maxvoltage), then the current
 * (0 <= I <= min(gun_maxcurrent, gun_perveance V^1.5, gun_maxpower / V)). The values actually
 * set are returned in *I and *V at once. VES_EINVAL (NULL, NaN, infinite): *I, *V unchanged. */
int set_gun_CV(double* I, double* V);

/* Set the control resistor of tether w to *R [Ohm], 0 <= R <= max_resistance. Returns VES_OK,
 * VES_CLAMPED (1) if too large, VES_TOO_SMALL (2) if too small (negative); the closest value is
 * set and returned in *R. VES_EINVAL / VES_EINDEX: nothing set, *R unchanged. */
int set_resistance(int w, double* R);

/* ---- reels ------------------------------------------------------------------------------------
 * Reel modes: (1) steady, waiting for command, (2) moving, waiting for command, (3) executing a
 * speed change command, (4) executing a length change command (ves_get_reel_mode()). */

/* Put the reel of tether w into constant outreeling at speed v [m/s] (negative: reel in). The
 * change from the present motion takes t [s]; if t is too short or not positive, the change is
 * as fast as the hardware allows (reel_maxacc). Before, any mode; during, mode 3; after, mode 1
 * if v == 0.0, else 2. Returns VES_OK, VES_CLAMPED if v is outside
 * [reel_minspeed, reel_maxspeed] (the sim uses the limit), VES_EINVAL, VES_EINDEX, VES_EUNAVAIL
 * if the tether is known to be cut (nothing is sent). */
int set_reel_speed(int w, double v, double t);

/* As set_reel_speed for the auxiliary tether reel of Remote Unit w. The sim multiplies v by the
 * ratio of the initial auxiliary to main tether length, so passing the same v as to
 * set_reel_speed() expands or contracts the rig isometrically. VES_EUNAVAIL without aux
 * tethers. */
int set_auxreel_speed(int w, double v, double t);

/* As set_reel_speed for the extra tether reel of Remote Unit w (same correction factor as
 * set_auxreel_speed, with the extra tether length). VES_EUNAVAIL without extra tethers. */
int set_extrareel_speed(int w, double v, double t);

/* Reel out dL [m] of tether w (negative: reel in) in about t [s] (t not positive or too short:
 * as fast as the hardware allows). Before, the mode is usually 1; if not, set_reel_speed(w,0,0)
 * is implicitly executed first. During, mode 4; after, mode 1. Returns VES_OK, VES_CLAMPED if
 * the speed limits forbid reeling in that direction (sent; the sim only stops the reel),
 * VES_EINVAL, VES_EINDEX, VES_EUNAVAIL if the tether is known to be cut (not sent). The sim's own
 * answer (also for a dL beyond what the reel holds) is in the events file. */
int change_tether_length(int w, double dL, double t);

/* As change_tether_length for extra tether w. VES_EUNAVAIL without extra tethers. */
int change_extratether_length(int w, double dL, double t);

/* ---- Remote Unit thrusters ----------------------------------------------------------------- */

/* Set the thrust of the Remote Unit thruster of tether w to F [N], directed perpendicular to
 * the tether in the spin plane along the Remote Unit's spin velocity: F > 0 spins the rig up,
 * F < 0 spins it down. Returns VES_OK, VES_EINVAL, VES_EINDEX. */
int set_thrust_scalar(int w, double F);

/* Set the Remote Unit thruster of tether w to the thrust vector (Fx, Fy, Fz) [N] in the
 * Sun-spacecraft frame (replaces a thrust scalar). Returns VES_OK, VES_EINVAL, VES_EINDEX. */
int set_thrust_vector(int w, double Fx, double Fy, double Fz);

/* For algorithm testing only: an additional constant z-directed force per unit length dFds
 * [N/m] on all tethers (global; it stays until changed). When tethers bend it also has a
 * component along the tether, unlike the solar wind force. Returns VES_OK or VES_EINVAL. */
int set_additional_force(double dFds);

/* ---- messages and user requests ------------------------------------------------------------ */

/* Show msg on the viewers' screen (and in the event log). At most 255 bytes are sent: returns
 * VES_OK, VES_CLAMPED if msg was truncated, VES_EINVAL if msg is NULL. */
int write_message(const char* msg);

/* 1 if the user has requested the "potential damping mode", else 0. */
int damping_mode_requested(void);

/* The spin-plane turning mode the user requested: -2 reverse Y-directed, -1 reverse X-directed,
 * 0 none, +1 X-directed, +2 Y-directed. */
int turning_mode_requested(void);

/* 1 if the user has requested the "inclined thrust maximisation mode", else 0. */
int inclined_thrust_maximisation_mode_requested(void);

/* 1 if tether 0 has been cut (user or event script) at this time, else 0. */
int tether0_cut(void);

/* ---- vesvision extensions (not in Table 2) -------------------------------------------------- */

/* Number of main tethers Nw of the rig (0 outside flight_init()/flight_step()). */
int ves_get_tether_count(void);

/* The flight algorithm period dt_flightalgo [s] (NaN outside flight_init()/flight_step()). */
double ves_get_dt_flightalgo(void);

/* Reel mode (1..4, see above) of tether w; VES_EINDEX / VES_EUNAVAIL on error. */
int ves_get_reel_mode(int w);

/* 1 if the rig has auxiliary (resp. extra) tethers, else 0. */
int ves_have_auxtethers(void);
int ves_have_extratethers(void);

/* The algorithm parameter `name` the user gave (flight_node --param NAME=VALUE, sim_node
 * algorithm_param = NAME=VALUE) into *value: VES_OK, or VES_EUNAVAIL if it was not given
 * (*value unchanged), VES_EINVAL if name or value is NULL. Parameters do not change during a
 * run. */
int ves_get_parameter(const char* name, double* value);

#ifdef __cplusplus
}
#endif

#endif /* VESFLIGHT_H */

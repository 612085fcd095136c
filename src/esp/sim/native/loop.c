/* The closed-loop creature step in C (paper section 2: sensors -> brain -> muscles -> physics).

   esp_run() advances K physics steps on a MuJoCo model/data pair: per step it senses
   (muscle lengths, photoreceptor ray casts), steps the compiled brain (synchronous update,
   drive overrides, pandemonium), writes muscle controls, integrates, accumulates
   measurements and records frames. It mirrors the plain-Python reference (esp.sim.rollout,
   esp.brain.reference, esp.sim.sensors, esp.brain.nodes) expression by expression, so the
   two are bit-identical when built with -O2 -ffp-contract=off and without -ffast-math.

   Node type codes arrive as ESP_T_* macros generated from esp/brain/nodes.py. */

#include <math.h>
#include <string.h>
#include <mujoco/mujoco.h>

enum { FAIL_NONE = 0, FAIL_NONFINITE = 1, FAIL_WARNING = 2, FAIL_SPEED = 3, FAIL_NODETYPE = 4 };
enum { ACC_WORK = 0, ACC_MAXSPEED, ACC_MAXFLOOR, ACC_COMX, ACC_COMY, ACC_COMZ, ACC_FAILVALUE,
       ACC_IMPACTX, ACC_IMPACTY, ACC_IMPACTZ, ACC_FRAMEPEAK };
enum { IST_FRAMES = 0, IST_FAILSTEP, IST_FAILCODE, IST_FAILINDEX, IST_SETTLED, IST_DESTROYED,
       IST_IMPACT };

typedef struct {
  /* brain spec */
  int n_nodes;
  const int* type;
  const double* params;          /* [n, 4] */
  const int* input_start;        /* [n + 1] */
  const int* input_index;
  const int* delay_offset;
  const int* delay_length;
  const int* sensor_index;
  const int* effector_index;
  int n_groups;
  const int* group_start;
  const int* group_member;
  /* brain state */
  double* out;
  double* prev;                  /* scratch: last step's outputs */
  double* dprev;                 /* derivative: previous input */
  double* delay_buf;
  int* delay_pos;
  int* delay_count;
  int* winners;                  /* [n_groups] */
  /* drive overrides */
  int n_overrides;
  const int* override_row;
  const double* override_value;
  /* model binding */
  int n_muscles;
  const int* muscle_tendon;
  const int* muscle_actuator;
  const double* muscle_rest;
  int n_receptors;
  const int* receptor_site;
  const int* receptor_body;
  int n_lights;
  const int* light_body;
  const double* light_strength;
  double falloff;
  int n_segments;
  const int* segment_body;
  const int* body_segment;       /* [nbody] segment index or -1 */
  int floor_geom;
  double speed_cap;
  /* scratch */
  double* muscle_signal;         /* [n_muscles] */
  double* receptor_signal;       /* [n_receptors] */
  double* ctrl;                  /* [n_muscles] */
  double* floor_seg;             /* [n_segments] */
  /* loop */
  long long step0;
  long long nsteps;
  long long measure_from;
  long long record_every;
  long long max_frames;
  /* records */
  double* rec_time;
  double* rec_xpos;
  double* rec_xquat;
  double* rec_com;
  double* rec_ctrl;
  double* rec_out;
  double* rec_muscle;
  double* rec_receptor;
  int* rec_winner;
  double* rec_light;
  double* rec_floor;
  double* rec_floor_total;
  /* accumulators and status */
  double* acc;
  long long* ist;
  /* targets (section 4.10): geom -> target index or -1; lethal flag per target */
  int n_targets;
  const int* geom_target;        /* [ngeom] */
  const int* target_lethal;      /* [n_targets] */
  double* target_force;          /* [n_targets] scratch: this step's normal force */
  long long* target_touch;       /* [n_targets] first step touched, -1 never */
  double* rec_target;            /* [frames, n_targets] */
  /* ground impact: first measured step whose floor force reaches impact_force (N) */
  double impact_force;
  /* immediate nodes (sigma, gate): computed after the others, in this order, from this
     step's outputs; groups immediate_groups[after[k]:after[k+1]] settle after slot k */
  int n_immediate;
  const int* immediate_rows;     /* [m] */
  const int* immediate_after;    /* [m + 2] */
  const int* immediate_groups;
  /* floor force averaged over the last impact_window steps (floor_ring[n % window]):
     peaks and impacts are measured on it, so a one-step contact spike is no impact */
  int impact_window;
  double* floor_ring;            /* [impact_window] */
  double* rec_floor_mean;        /* [frames] that average at each frame */
  double* rec_floor_peak;        /* [frames] its largest value over the steps since the
                                    previous frame (acc[ACC_FRAMEPEAK] collects it) */
  /* takeover restarts (BrainSpec.clock_sigma): a node's brain time counts from
     clock_origin[i]; restart_rows[w] turning on from 0 restarts the nodes it clocks */
  int n_restart;
  const int* restart_rows;       /* [n_restart] */
  const int* clock_sigma;        /* [n] sigma row or -1 */
  int* restart_on;               /* [n_restart] state: that sigma node was on last step */
  long long* clock_origin;       /* [n] state */
} esp_loop;

static double clip01(double v) {
  if (v > 1.0) return 1.0;
  if (v >= 0.0) return v;
  return 0.0;
}

static double arg(const esp_loop* L, int i, int k) {
  int a = L->input_start[i], b = L->input_start[i + 1];
  if (a + k >= b) return 0.0;
  int r = L->input_index[a + k];
  return r >= 0 ? L->prev[r] : 0.0;
}

/* pandemonium in group g: the most active member alone keeps its output; ties go to
   the member listed first; all zero: no winner (-1) */
static void settle(esp_loop* L, int g) {
  int best = -1;
  double best_value = 0.0;
  int a = L->group_start[g], b = L->group_start[g + 1];
  for (int k = a; k < b; k++) {
    int r = L->group_member[k];
    if (r >= 0 && L->out[r] > best_value) { best = k - a; best_value = L->out[r]; }
  }
  for (int k = a; k < b; k++) {
    int r = L->group_member[k];
    if (r >= 0 && k - a != best) L->out[r] = 0.0;
  }
  L->winners[g] = best;
}

/* a restarting skill's sigma node on now and 0 the step before: its nodes' time
   starts at the next step, their delays and derivatives empty, as at step 0 */
static void restart(esp_loop* L, long long n) {
  for (int w = 0; w < L->n_restart; w++) {
    int r = L->restart_rows[w];
    int on = L->out[r] > 0.0;
    if (on && !L->restart_on[w]) {
      for (int i = 0; i < L->n_nodes; i++) {
        if (L->clock_sigma[i] != r) continue;
        L->clock_origin[i] = n + 1;
        L->dprev[i] = 0.0;
        L->delay_pos[i] = 0;
        L->delay_count[i] = 0;
      }
    }
    L->restart_on[w] = on;
  }
}

/* one brain step at step index n; returns 0 or FAIL_NODETYPE */
static int brain_step(esp_loop* L, long long n, double dt) {
  memcpy(L->prev, L->out, sizeof(double) * L->n_nodes);
  for (int i = 0; i < L->n_nodes; i++) {
    const double* p = L->params + 4 * i;
    double t = (double)(n - L->clock_origin[i]) * dt;
    double x, y, v;
    switch (L->type[i]) {
      case ESP_T_CONSTANT: v = clip01(p[0]); break;
      case ESP_T_SINUSOIDAL:
        v = clip01(0.5 + 0.5 * p[2] * sin(2.0 * M_PI * (p[0] * t + p[1])));
        break;
      case ESP_T_COMPLEMENT: v = clip01(1.0 - arg(L, i, 0)); break;
      case ESP_T_SCALE: v = clip01(p[0] * arg(L, i, 0)); break;
      case ESP_T_MULTIPLY: v = clip01(arg(L, i, 0) * arg(L, i, 1)); break;
      case ESP_T_DIVIDE:
        x = arg(L, i, 0); y = arg(L, i, 1);
        /* Python's max(y, 1e-6) keeps y unless 1e-6 > y */
        v = clip01(x / (1e-6 > y ? 1e-6 : y));
        break;
      case ESP_T_SUM: v = clip01(arg(L, i, 0) + arg(L, i, 1)); break;
      case ESP_T_DIFFERENCE: v = clip01(arg(L, i, 0) - arg(L, i, 1)); break;
      case ESP_T_DERIVATIVE:
        x = arg(L, i, 0);
        v = clip01(0.5 + 0.5 * p[0] * (x - L->dprev[i]) / dt);
        L->dprev[i] = x;
        break;
      case ESP_T_THRESHOLD: v = arg(L, i, 0) > p[0] ? 1.0 : 0.0; break;
      case ESP_T_SWITCH: v = arg(L, i, 0) > 0.5 ? clip01(arg(L, i, 1)) : clip01(arg(L, i, 2)); break;
      case ESP_T_DELAY: {
        /* ring buffer of the last `steps` inputs; output 0 until it has filled */
        double* buf = L->delay_buf + L->delay_offset[i];
        int len = L->delay_length[i], pos = L->delay_pos[i];
        v = L->delay_count[i] >= len ? clip01(buf[pos]) : 0.0;
        buf[pos] = arg(L, i, 0);
        L->delay_pos[i] = pos + 1 == len ? 0 : pos + 1;
        if (L->delay_count[i] < len) L->delay_count[i]++;
        break;
      }
      case ESP_T_ABSOLUTE_DIFFERENCE: v = clip01(fabs(arg(L, i, 0) - arg(L, i, 1))); break;
      case ESP_T_SIGMA: case ESP_T_GATE: v = 0.0; break;  /* immediate: computed below */
      case ESP_T_MUSCLE: v = clip01(arg(L, i, 0)); break;
      case ESP_T_MUSCLE_LENGTH:
        v = L->sensor_index[i] >= 0 ? L->muscle_signal[L->sensor_index[i]] : 0.0;
        break;
      case ESP_T_PHOTORECEPTOR:
        v = L->sensor_index[i] >= 0 ? L->receptor_signal[L->sensor_index[i]] : 0.0;
        break;
      default: return FAIL_NODETYPE;
    }
    L->out[i] = v;
  }
  for (int k = 0; k < L->n_overrides; k++) {
    int r = L->override_row[k], c = L->type[r];
    if (c != ESP_T_SIGMA && c != ESP_T_GATE) L->out[r] = clip01(L->override_value[k]);
  }
  int m = L->n_immediate;
  for (int k = 0; k < m; k++) {
    int i = L->immediate_rows[k];
    int a = L->input_start[i], b = L->input_start[i + 1];
    double v;
    if (L->type[i] == ESP_T_SIGMA) {
      double total = 0.0;
      for (int q = a; q < b; q++) total += L->input_index[q] >= 0 ? L->out[L->input_index[q]] : 0.0;
      v = clip01(total);
    } else {
      double x = a < b && L->input_index[a] >= 0 ? L->out[L->input_index[a]] : 0.0;
      double y = a + 1 < b && L->input_index[a + 1] >= 0 ? L->out[L->input_index[a + 1]] : 0.0;
      v = clip01(x * y);
    }
    for (int q = 0; q < L->n_overrides; q++)
      if (L->override_row[q] == i) v = clip01(L->override_value[q]);
    L->out[i] = v;
    for (int g = L->immediate_after[k]; g < L->immediate_after[k + 1]; g++)
      settle(L, L->immediate_groups[g]);
  }
  for (int g = L->immediate_after[m]; g < L->immediate_after[m + 1]; g++)
    settle(L, L->immediate_groups[g]);
  restart(L, n);
  return 0;
}

static void sense(esp_loop* L, const mjModel* m, mjData* d) {
  static const mjtByte group[6] = {1, 1, 1, 0, 0, 0};
  for (int j = 0; j < L->n_muscles; j++)
    L->muscle_signal[j] = clip01(d->ten_length[L->muscle_tendon[j]] / L->muscle_rest[j] - 0.5);
  for (int k = 0; k < L->n_receptors; k++) {
    const mjtNum* eye = d->site_xpos + 3 * L->receptor_site[k];
    const mjtNum* xm = d->site_xmat + 9 * L->receptor_site[k];
    double fx = xm[2], fy = xm[5], fz = xm[8];
    double total = 0.0;
    for (int l = 0; l < L->n_lights; l++) {
      const mjtNum* lp = d->xpos + 3 * L->light_body[l];
      double contribution = 0.0;
      mjtNum vec[3] = {lp[0] - eye[0], lp[1] - eye[1], lp[2] - eye[2]};
      double dist = sqrt(vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2]);
      if (dist > 0.0) {
        double c = vec[0] / dist * fx + vec[1] / dist * fy + vec[2] / dist * fz;
        if (c > 0.0) {
          int geomid = -1;
#if mjVERSION_HEADER >= 4000000
          double x = mj_ray(m, d, eye, vec, group, 1, L->receptor_body[k], &geomid, NULL);
#else
          double x = mj_ray(m, d, eye, vec, group, 1, L->receptor_body[k], &geomid);
#endif
          if (!(x >= 0.0 && x < 1.0)) {
            double q = dist / L->falloff;
            contribution = L->light_strength[l] * c / (1.0 + q * q);
          }
        }
      }
      total += contribution;
    }
    L->receptor_signal[k] = clip01(total);
  }
}

static void fail(esp_loop* L, long long n, int code, int index, double value) {
  L->ist[IST_FAILSTEP] = n;
  L->ist[IST_FAILCODE] = code;
  L->ist[IST_FAILINDEX] = index;
  L->acc[ACC_FAILVALUE] = value;
}

/* Runs L->nsteps steps from global step L->step0; stops at the first failure.
   Returns the number of steps completed. */
long long esp_run(const mjModel* m, mjData* d, esp_loop* L) {
  double dt = m->opt.timestep;
  int ns = L->n_segments;
  long long done = 0;
  for (long long n = L->step0; n < L->step0 + L->nsteps; n++) {
    mj_step1(m, d);
    /* fastest creature body (linear velocity of its frame origin) */
    double top = 0.0;
    int top_seg = -1;
    for (int s = 0; s < ns; s++) {
      mjtNum vel[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, L->segment_body[s], vel, 0);
      double speed = sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]);
      if (top_seg < 0 || speed > top) { top = speed; top_seg = s; }
    }
    if (top > L->speed_cap) { fail(L, n, FAIL_SPEED, top_seg, top); break; }
    sense(L, m, d);
    if (brain_step(L, n, dt)) { fail(L, n, FAIL_NODETYPE, 0, 0.0); break; }
    for (int j = 0; j < L->n_muscles; j++) L->ctrl[j] = 0.0;
    for (int i = 0; i < L->n_nodes; i++)
      if (L->effector_index[i] >= 0) L->ctrl[L->effector_index[i]] = L->out[i];
    for (int j = 0; j < L->n_muscles; j++) d->ctrl[L->muscle_actuator[j]] = L->ctrl[j];
    double now = d->time;
    mj_step2(m, d);

    /* normal force between creature segments and the floor or a target, this step; the
       ground's (floor_seg, floor_total) is the floor's and every vulnerable target's */
    double floor_total = 0.0;
    int destroyed = 0;
    for (int s = 0; s < ns; s++) L->floor_seg[s] = 0.0;
    for (int t = 0; t < L->n_targets; t++) L->target_force[t] = 0.0;
    for (int c = 0; c < d->ncon; c++) {
      const mjContact* con = d->contact + c;
      int other, target = -1;
      if (con->geom[0] == L->floor_geom) other = con->geom[1];
      else if (con->geom[1] == L->floor_geom) other = con->geom[0];
      else if (L->n_targets > 0 && L->geom_target[con->geom[0]] >= 0) {
        target = L->geom_target[con->geom[0]]; other = con->geom[1];
      } else if (L->n_targets > 0 && L->geom_target[con->geom[1]] >= 0) {
        target = L->geom_target[con->geom[1]]; other = con->geom[0];
      } else continue;
      if (other < 0 || con->efc_address < 0) continue;
      int seg = L->body_segment[m->geom_bodyid[other]];
      if (seg < 0) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      if (target >= 0) {
        L->target_force[target] += f[0];
        if (L->target_touch[target] < 0) L->target_touch[target] = n;
        if (L->target_lethal[target]) { destroyed = 1; continue; }
        /* a vulnerable disc lies on the floor: a blow on it strikes the ground there */
      }
      L->floor_seg[seg] += f[0];
      floor_total += f[0];
    }
    L->floor_ring[n % L->impact_window] = floor_total;
    double floor_mean = 0.0;
    for (int k = 0; k < L->impact_window; k++) floor_mean += L->floor_ring[k];
    floor_mean = floor_mean / L->impact_window;
    if (floor_mean > L->acc[ACC_FRAMEPEAK]) L->acc[ACC_FRAMEPEAK] = floor_mean;
    if (n >= L->measure_from) {
      double work = 0.0;
      for (int j = 0; j < L->n_muscles; j++)
        work += fabs(d->actuator_force[L->muscle_actuator[j]] * d->ten_velocity[L->muscle_tendon[j]]) * dt;
      L->acc[ACC_WORK] += work;
      if (top > L->acc[ACC_MAXSPEED]) L->acc[ACC_MAXSPEED] = top;
      if (floor_mean > L->acc[ACC_MAXFLOOR]) L->acc[ACC_MAXFLOOR] = floor_mean;
      if (L->impact_force > 0.0 && L->ist[IST_IMPACT] < 0 && floor_mean >= L->impact_force) {
        const mjtNum* c = d->subtree_com + 3 * L->segment_body[0];
        L->ist[IST_IMPACT] = n;
        L->acc[ACC_IMPACTX] = c[0]; L->acc[ACC_IMPACTY] = c[1]; L->acc[ACC_IMPACTZ] = c[2];
      }
    }
    if (n == L->measure_from) {
      const mjtNum* com = d->subtree_com + 3 * L->segment_body[0];
      L->acc[ACC_COMX] = com[0]; L->acc[ACC_COMY] = com[1]; L->acc[ACC_COMZ] = com[2];
      L->ist[IST_SETTLED] = 1;
    }
    if (n % L->record_every == 0 && L->ist[IST_FRAMES] < L->max_frames) {
      long long f = L->ist[IST_FRAMES]++;
      L->rec_time[f] = now;
      for (int s = 0; s < ns; s++) {
        int b = L->segment_body[s];
        memcpy(L->rec_xpos + 3 * (f * ns + s), d->xpos + 3 * b, 3 * sizeof(double));
        memcpy(L->rec_xquat + 4 * (f * ns + s), d->xquat + 4 * b, 4 * sizeof(double));
        L->rec_floor[f * ns + s] = L->floor_seg[s];
      }
      memcpy(L->rec_com + 3 * f, d->subtree_com + 3 * L->segment_body[0], 3 * sizeof(double));
      memcpy(L->rec_ctrl + f * L->n_muscles, L->ctrl, L->n_muscles * sizeof(double));
      memcpy(L->rec_out + f * L->n_nodes, L->out, L->n_nodes * sizeof(double));
      memcpy(L->rec_muscle + f * L->n_muscles, L->muscle_signal, L->n_muscles * sizeof(double));
      memcpy(L->rec_receptor + f * L->n_receptors, L->receptor_signal,
             L->n_receptors * sizeof(double));
      memcpy(L->rec_winner + f * L->n_groups, L->winners, L->n_groups * sizeof(int));
      for (int l = 0; l < L->n_lights; l++)
        memcpy(L->rec_light + 3 * (f * L->n_lights + l), d->xpos + 3 * L->light_body[l],
               3 * sizeof(double));
      L->rec_floor_total[f] = floor_total;
      L->rec_floor_mean[f] = floor_mean;
      L->rec_floor_peak[f] = L->acc[ACC_FRAMEPEAK];
      L->acc[ACC_FRAMEPEAK] = 0.0;
      for (int t = 0; t < L->n_targets; t++)
        L->rec_target[f * L->n_targets + t] = L->target_force[t];
    }
    done++;
    /* touching a dangerous target ends the rollout: destroyed, not a physics failure */
    if (destroyed) { L->ist[IST_DESTROYED] = n; break; }
    int bad = 0;
    for (int i = 0; i < m->nq && !bad; i++) bad = !isfinite(d->qpos[i]);
    for (int i = 0; i < m->nv && !bad; i++) bad = !isfinite(d->qvel[i]);
    if (bad) { fail(L, n, FAIL_NONFINITE, 0, 0.0); break; }
    for (int w = 0; w < mjNWARNING; w++)
      if (d->warning[w].number > 0) { fail(L, n, FAIL_WARNING, w, 0.0); return done; }
  }
  return done;
}

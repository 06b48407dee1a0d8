# wsdf-slam configuration. Every key is optional; the values below are the defaults.
# Units are in the key names; angles are degrees. Unknown keys are errors.
front_end:
  kind: wsdf-lm                # wsdf-lm (the paper's WSDF map + Levenberg–Marquardt) or hector-gn (baseline)
  use_odometry: true           # odometry increment as the initial guess
  constant_velocity: true      # without odometry: predict with the last velocity
  try_alternative_predictions: true   # also match from constant-velocity and no-motion guesses, keep the best
  alternative_min_difference_m: 0.05  # ... when they differ from the odometry guess by more than this
  alternative_min_difference_deg: 2.0
  no_motion_max_odometry_step_m: 1.0  # ... but no no-motion guess once odometry moved this far (0: always)
  odometry_prior_sigma_m: 0.5  # choose between the predictions' matches by cost + a prior around odometry (0: cost only)
  odometry_prior_sigma_deg: 5.73
  match_prior_translation_weight: 0.01  # odometry as a prior inside each match, per scan point and m² (0: off) ...
  match_prior_rotation_weight: 0.05     # ... and per rad²: a corridor's axis is held at the odometry
  match_prior_rotation_falloff_m: 0.1   # ... the rotation weight / (1 + odometry step / this)² (0: constant; BENCHMARKS §9.5, §9.11)
  rotation_hypotheses_deg: [10.0, 20.0]  # also match from the odometry guess turned by ± these ([] off) ...
  rotation_hypotheses_min_motion_m: 0.3   # ... when odometry moved this far since the previous scan
  rotation_hypotheses_min_motion_deg: 8.594  # ... or turned this much
  odometry_calibration:        # learn the odometry's scale and heading bias from the matches, correct its steps
    enabled: false             # off: it fixed some drifting logs and broke others at long steps (BENCHMARKS §9.15)
    min_distance_m: 10.0       # applied once learnt over this much odometry distance
    min_step_m: 0.1            # shorter steps are left out
    max_translation_residual_m: 0.3  # steps the match contradicts by more are left out (slips, wrong matches)
    max_rotation_residual_deg: 10.0
    max_along_track_sigma_ratio: 2.0 # the scale only from matches that see the direction of travel (not a corridor's axis)
    max_scale_correction: 0.2  # clamps: 1 ± this ...
    max_heading_bias_deg_per_m: 10.0 # ... ± this ...
    max_rotation_scale_correction: 0.2  # ... and turns scaled by 1 ± this
  wide_search:                 # after a long step (a gap, dropped scans), when the match does not fit the submap ...
    min_motion_m: 1.0          # ... (odometry moved this far; 0: off; needs submaps) ...
    min_score: 0.1             # ... (no pose near it scores this, mean probability) ...
    window_base_m: 0.3         # ... branch and bound around the odometry guess, ±(this ...
    window_per_m: 0.3          # ... + this · the step) metres ...
    max_window_m: 2.0          # ... at most this ...
    window_deg: 45.0           # ... and ± this in yaw; its best pose (if it scores min_score) replaces the match
  max_correction_m: 1.0        # a match further than this from the prediction is rejected
  max_correction_deg: 34.38
  sensor_pose: {x_m: 0.0, y_m: 0.0, yaw_deg: 0.0}   # the 2D scan's frame in the robot's base frame
  scan_filter:
    min_range_m: 0.1
    max_range_m: 40.0
  motion_filter:               # a scan is inserted into the map after this much motion or time
    min_distance_m: 0.2
    min_angle_deg: 5.0
    max_interval_s: 5.0
  wsdf_lm:
    levels: 3                  # pyramid: resolution_m · 2^l for l = 0 .. levels-1
    map:
      resolution_m: 0.05
      update_radius_cells: 3   # K (paper §3.1.2)
      min_points_per_fit: 3    # fewer points in a cell: fit the line to the 3×3 neighbourhood
      deming_error_variance_ratio: 1.0
      weight:                  # eq. (1) and the r% rule
        min_distance_m: 5.0    # d_min (5 m: chosen on the CSAIL and corrected logs, see docs/BENCHMARKS.md)
        max_distance_m: 40.0   # d_max
        max_weight: 1.0        # W_max
        skip_ratio: 0.1        # r% as a fraction of w_last_max
        max_accumulated_weight: 20.0   # cap on W, in units of W_max
    lm:
      max_iterations: 10       # per level
      initial_damping_factor: 1.0e-4   # τ: μ0 = τ·max(diag(JᵀJ))
      gradient_tolerance: 1.0e-10
      step_tolerance: 1.0e-4
      max_damping: 1.0e10
      min_points_in_map: 20
      loss: {kind: none, scale: 0.1}   # none, huber or cauchy; scale in metres
  hector_gn:
    levels: 3
    map:
      resolution_m: 0.05
      hit_probability: 0.9
      miss_probability: 0.4
      max_log_odds: 10.0
    gn:
      coarse_iterations: 3
      fine_iterations: 5
      max_rotation_step_deg: 11.46
      step_tolerance: 1.0e-6
      min_points_in_map: 20
slam:                          # wsdf-offline --slam and wsdf-slamd (core/slam; docs/BENCHMARKS.md §9)
  scans_per_submap: 120        # a submap holds at least this many inserted scans ...
  submap_min_path_length_m: 0.0  # ... and this much path (0: scans alone; BENCHMARKS §9.5); two active submaps overlap by half
  max_scans_per_submap: 600    # ... but finishes at this many scans whatever its path (a robot standing still)
  submap_max_path_length_m: 40.0  # ... and once it spans this much path, with fewer scans (0: off; BENCHMARKS §9.9)
  min_scans_per_submap: 10     # ... but never with fewer than this many
  pose_graph:                  # constraint standard deviations (information = 1/σ²)
    intra_submap_sigma_m: 0.03      # scan -> submap, from the front-end's match
    intra_submap_sigma_deg: 0.401
    intra_submap_max_anisotropy: 3.0  # σ along the match's weak direction, up to this × the above (1: isotropic; §9.14)
    loop_closure_sigma_m: 0.01      # scan -> finished submap, from branch and bound + refinement
    loop_closure_sigma_deg: 0.172
    loop_closure_loss: huber        # robust loss on loop closures: huber or cauchy ...
    loop_closure_loss_scale: 5.0    # ... with this scale, in standard deviations
    loop_closure_max_residual_sigmas: 100.0  # each optimisation: solve, leave out closures this far off, solve again (0: one pass)
    odometry_sigma_m: 0.05          # consecutive nodes: σ = floor + part per metre travelled
    odometry_sigma_per_m: 0.1
    odometry_sigma_deg: 1.146
    odometry_sigma_deg_per_m: 5.73
    optimize_every_n_nodes: 30
    max_optimizer_iterations: 20
    max_optimizer_time_s: 5.0
  loop_closure:
    search_distance_m: 15.0         # candidates: finished submaps with a node this close to the scan
    every_n_nodes: 3                # search for every n-th node only ...
    max_candidates_per_node: 3      # ... against at most this many candidates, nearest first
    min_node_separation: 120        # submaps whose last scan is fewer nodes back are not loops
    max_refinement_correction_m: 0.3   # the refinement may move the branch-and-bound pose this far
    refinement_levels: 2            # the refinement matches on this many of the submap's finest pyramid levels
    tracked_path_m: 10.0            # a submap the graph already ties to the last this-many metres of path ...
    tracked_window_m: 1.0           # ... is searched only this far (x and y) ...
    tracked_window_yaw_deg: 10.0    # ... and this far in yaw around the estimate (0 m path: always the full window)
    branch_and_bound:               # window around the current estimate and the acceptance score
      window_x_m: 7.0
      window_y_m: 7.0
      window_yaw_deg: 30.0
      depth: 7
      min_score: 0.55               # mean probability of the scan's cells, 0..1
      max_range_m: 15.0             # points beyond are left out of the search (they set the angular step)
    voxel_filter:                   # the points branch and bound scores (the refinement uses all)
      max_length_m: 0.9
      min_num_points: 100
localisation:                  # localisation-only mode against a saved map (wsdf-offline --localise, wsdf-slamd
                               # state.load_state; core/localisation; docs/BENCHMARKS.md §12-13)
  submaps_per_scan: 2          # each scan is matched against the frozen submaps with a node nearest its prediction
  min_score: 0.5               # a match is good at this mean probability of the scan's cells, 0..1 ...
  max_correction_m: 1.0        # ... when it moves the prediction no farther than this
  max_correction_deg: 34.377
  lost_after_scans: 3          # this many bad scans in a row: lost (relocalisation starts by itself)
  confirm_scans: 3             # a relocalised pose is trusted once this many following scans match from it
  use_odometry: true           # predict with the odometry increments (else: the last pose)
  relocalisation:              # without a vocabulary: branch and bound over the submaps near the last good pose
    candidates_per_scan: 3     # submaps searched per scan while lost
    search_distance_m: 25.0    # submaps this close to the last good pose
    branch_and_bound:          # the search (a whole submap at every rotation when there is no guess)
      window_x_m: 10.0
      window_y_m: 10.0
      window_yaw_deg: 180.0
      depth: 7
      min_score: 0.5
      max_range_m: 15.0
  appearance:                  # with a vocabulary: bag of words over the whole map, RANSAC, one small search each
    window_scans: 8            # the query: a local map of the last scans ...
    min_window_scans: 3        # ... or of the last 3 when those find nothing (a window across a kidnapping)
    point_spacing_m: 0.25      # the query's verification points, one per square of this size
    top_k: 16                  # database candidates verified by RANSAC
    max_verified: 8            # ... of which the best by inliers are searched by branch and bound
    accept_score: 0.52         # branch-and-bound score to accept a pose
    ambiguity_margin: 0.03     # two distinct poses scoring within this: "ambiguous, move the robot"
    min_query_features: 50     # a query map with fewer features has too little structure: not looked up
    corroboration_min_score: 0.48  # below accept_score, a pose that two submaps agree on is accepted
                               # when the better of them scores this (0: off; BENCHMARKS §13.5)
    whole_submap_candidates: 0 # when nothing is found: this many submaps searched whole at the walls'
                               # rotations (0.1-0.8 s per query on the localiser's thread; BENCHMARKS §13.2)

; auvplan obligation lane_mid_u_nonnegative/survey_fix_mid
; claim: action 'survey_fix_mid' preserves invariant 'lane_mid_u_nonnegative' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun leg_length () Real)
(declare-fun survey_data () Real)
(declare-fun data_threshold () Real)
(declare-fun uncertainty_survey () Real)
(declare-fun bit_rate (area) Real)
(declare-fun time_transit (waypoint waypoint) Real)
(declare-fun time_gps (waypoint waypoint) Real)
(declare-fun time_revisit (waypoint waypoint area) Real)
(declare-fun time_comm (waypoint waypoint area) Real)
(declare-fun uncertainty_transit (waypoint waypoint) Real)
(declare-fun uncertainty_gps (waypoint waypoint) Real)
(declare-fun uncertainty_revisit (waypoint waypoint area) Real)
(declare-fun uncertainty_comm (waypoint waypoint area) Real)
(declare-fun time_fix_mid (waypoint waypoint) Real)
(declare-fun uncertainty_fix_mid (waypoint waypoint) Real)
(declare-fun lane_slope_gps (waypoint waypoint) Real)
(declare-fun lane_slope_revisit (waypoint waypoint area) Real)
(declare-fun lane_slope_fix_mid (waypoint waypoint) Real)
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun lane_start_u () Real)
(declare-fun lane_mid_u () Real)
(declare-fun lane_mid_restart_u () Real)
(declare-fun lane_end_u () Real)
(declare-fun lane_drift_start () Real)
(declare-fun lane_drift_mid () Real)
(declare-fun lane_drift_mid_restart () Real)
(declare-fun lane_drift_end () Real)
(declare-fun max_uncertainty () Real)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(declare-fun lane_overlap_end (waypoint waypoint) Real)
(declare-fun lane_overlap_mid (waypoint waypoint) Real)
(declare-fun is_fix_mid (waypoint waypoint) Bool)
(declare-fun lane_overlap_start (waypoint waypoint) Real)
(declare-fun is_survey (waypoint waypoint) Bool)
(assert
 (> survey_speed 0.0))
(assert
 (>= leg_length 0.0))
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (>= uncertainty_survey 0.0))
(assert
 (forall ((var.v area) )(let ((?x44 (bit_rate var.v)))
 (> ?x44 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x53 (time_transit var.w1 var.w2)))
 (>= ?x53 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x56 (time_gps var.w1 var.w2)))
 (>= ?x56 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x61 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x61 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x64 (time_comm var.w1 var.w2 var.v)))
 (>= ?x64 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x59 (uncertainty_transit var.w1 var.w2)))
 (>= ?x59 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x69 (uncertainty_gps var.w1 var.w2)))
 (>= ?x69 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x73 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x73 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x76 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x76 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x72 (time_fix_mid var.w1 var.w2)))
 (>= ?x72 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x81 (uncertainty_fix_mid var.w1 var.w2)))
 (>= ?x81 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x84 (lane_slope_gps var.w1 var.w2)))
 (>= ?x84 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x88 (lane_slope_revisit var.w1 var.w2 var.v)))
 (>= ?x88 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x87 (lane_slope_fix_mid var.w1 var.w2)))
 (>= ?x87 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x98 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x98)))
 )
(assert
 (or (and can_survey (not can_transit)) (and (not can_survey) can_transit)))
(assert
 (>= total_time 0.0))
(assert
 (>= total_uncertainty 0.0))
(assert
 (>= total_data 0.0))
(assert
 (< total_data data_threshold))
(assert
 (>= lane_start_u 0.0))
(assert
 (>= lane_mid_u 0.0))
(assert
 (>= lane_mid_restart_u 0.0))
(assert
 (>= lane_end_u 0.0))
(assert
 (>= lane_drift_start 0.0))
(assert
 (>= lane_drift_mid 0.0))
(assert
 (>= lane_drift_mid_restart 0.0))
(assert
 (>= lane_drift_end 0.0))
(assert
 (<= total_uncertainty max_uncertainty))
(assert
 (let ((?x148 (/ uncertainty_survey 2.0)))
 (let ((?x153 (uncertainty_fix_mid arg.from arg.to)))
 (let ((?x162 (+ ?x153 ?x148)))
 (let ((?x158 (lane_overlap_end arg.from arg.to)))
 (let (($x152 (is_fix_mid arg.from arg.to)))
 (let ((?x150 (lane_overlap_mid arg.from arg.to)))
 (let (($x142 (is_survey arg.from arg.to)))
 (let (($x141 (auv_at arg.from)))
 (and $x141 can_survey $x142 (< (+ total_data survey_data) data_threshold) (<= lane_drift_end (lane_overlap_start arg.from arg.to)) (<= (+ lane_drift_mid_restart ?x148) ?x150) $x152 (<= (+ lane_mid_u ?x153) ?x150) (<= (+ (+ lane_start_u ?x153) ?x148) ?x158) (<= (+ total_uncertainty ?x148) max_uncertainty) (<= ?x162 max_uncertainty)))))))))))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct survey_speed 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (and (distinct 2.0 0.0) true))
(assert
 (let (($x245 (>= (+ total_uncertainty (* (/ 1.0 2.0) uncertainty_survey)) 0.0)))
 (not $x245)))
(check-sat)

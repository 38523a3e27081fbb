; auvplan obligation auv_at_some_waypoint/transit_gps
; claim: action 'transit_gps' preserves invariant 'auv_at_some_waypoint' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun leg_length (waypoint waypoint) Real)
(declare-fun survey_data () Real)
(declare-fun data_threshold () Real)
(declare-fun uncertainty_survey (waypoint waypoint) Real)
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
(declare-fun has_survey (waypoint) Bool)
(declare-fun is_gps (waypoint waypoint) Bool)
(assert
 (> survey_speed 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x36 (leg_length var.w1 var.w2)))
 (>= ?x36 0.0)))
 )
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x45 (uncertainty_survey var.w1 var.w2)))
 (>= ?x45 0.0)))
 )
(assert
 (forall ((var.v area) )(let ((?x48 (bit_rate var.v)))
 (> ?x48 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x55 (time_transit var.w1 var.w2)))
 (>= ?x55 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x58 (time_gps var.w1 var.w2)))
 (>= ?x58 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x63 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x63 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x66 (time_comm var.w1 var.w2 var.v)))
 (>= ?x66 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x61 (uncertainty_transit var.w1 var.w2)))
 (>= ?x61 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x71 (uncertainty_gps var.w1 var.w2)))
 (>= ?x71 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x75 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x75 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x78 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x78 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x74 (time_fix_mid var.w1 var.w2)))
 (>= ?x74 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x83 (uncertainty_fix_mid var.w1 var.w2)))
 (>= ?x83 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x86 (lane_slope_gps var.w1 var.w2)))
 (>= ?x86 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x90 (lane_slope_revisit var.w1 var.w2 var.v)))
 (>= ?x90 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x89 (lane_slope_fix_mid var.w1 var.w2)))
 (>= ?x89 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x100 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x100)))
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
 (let (($x149 (or (and (has_survey arg.to) (< survey_data data_threshold)) and)))
 (let (($x144 (is_gps arg.from arg.to)))
 (let (($x143 (auv_at arg.from)))
 (and $x143 can_transit $x144 $x149 (<= (uncertainty_gps arg.from arg.to) max_uncertainty))))))
(assert
 (let (($x226 (exists ((var.w waypoint) )(or (= arg.to var.w) (and (not (= arg.from var.w)) (auv_at var.w))))
 ))
 (not $x226)))
(check-sat)

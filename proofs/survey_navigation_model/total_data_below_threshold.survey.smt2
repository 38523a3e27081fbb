; auvplan obligation total_data_below_threshold/survey
; claim: action 'survey' preserves invariant 'total_data_below_threshold' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun sonar_range () Real)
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
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun total_width () Real)
(declare-fun max_uncertainty () Real)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(declare-fun is_survey (waypoint waypoint) Bool)
(assert
 (> survey_speed 0.0))
(assert
 (> sonar_range 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x40 (leg_length var.w1 var.w2)))
 (>= ?x40 0.0)))
 )
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x49 (uncertainty_survey var.w1 var.w2)))
 (>= ?x49 0.0)))
 )
(assert
 (forall ((var.v area) )(let ((?x52 (bit_rate var.v)))
 (> ?x52 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x59 (time_transit var.w1 var.w2)))
 (>= ?x59 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x62 (time_gps var.w1 var.w2)))
 (>= ?x62 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x67 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x67 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x70 (time_comm var.w1 var.w2 var.v)))
 (>= ?x70 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x65 (uncertainty_transit var.w1 var.w2)))
 (>= ?x65 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x75 (uncertainty_gps var.w1 var.w2)))
 (>= ?x75 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x79 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x79 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x82 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x82 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x89 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x89)))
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
 (>= total_width 0.0))
(assert
 (<= total_uncertainty max_uncertainty))
(assert
 (let ((?x120 (uncertainty_survey arg.from arg.to)))
 (let ((?x121 (+ total_uncertainty ?x120)))
 (let (($x124 (< (+ total_data survey_data) data_threshold)))
 (let (($x119 (is_survey arg.from arg.to)))
 (let (($x118 (auv_at arg.from)))
 (and $x118 can_survey $x119 (> sonar_range ?x121) $x124 (<= ?x121 max_uncertainty))))))))
(assert
 (and (distinct survey_speed 0.0) true))
(assert
 (let (($x124 (< (+ total_data survey_data) data_threshold)))
 (not $x124)))
(check-sat)

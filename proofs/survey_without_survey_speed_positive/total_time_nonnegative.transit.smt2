; auvplan obligation total_time_nonnegative/transit
; claim: action 'transit' preserves invariant 'total_time_nonnegative' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun sonar_range () Real)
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
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun total_width () Real)
(declare-fun is_transit (waypoint waypoint) Bool)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(assert
 (> sonar_range 0.0))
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
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x83 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x83)))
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
 (let (($x108 (is_transit arg.from arg.to)))
 (let (($x107 (auv_at arg.from)))
 (and $x107 can_transit $x108))))
(assert
 (let (($x144 (>= (+ total_time (time_transit arg.from arg.to)) 0.0)))
 (not $x144)))
(check-sat)

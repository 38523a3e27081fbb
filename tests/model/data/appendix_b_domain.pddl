; Listing B.1 of the thesis (appendix B-1): PDDL domain file - AUV Survey.
; Transcribed from the seed text with the text-extraction damage removed (comment lines that lost their ';',
; ": parameters" -> ":parameters", "(total time)" -> "(total_time)", "(\texttt{area_width})" -> "(area_width)",
; "is survey" -> "is_survey", "can transit" -> "can_transit", lines that the extraction split or reordered put
; back together); the PDDL itself is unchanged.
(define (domain auv_survey)
  (:requirements :strips :typing :fluents)
  (:types
    ; Waypoints to move between
    waypoint
    ; Revisit or communication area
    area
  )
  (:predicates
    ; The location of the AUV
    (auv_at ?wp - waypoint)
    ; What the AUV is supposed to do at this point
    (can_survey) ; It should follow a survey track
    (can_transit) ; It should do a transit-type action
    ; Whether it is permitted to survey or transit between waypoints
    (is_survey ?from ?to - waypoint)
    (is_transit ?from ?to - waypoint)
    (is_gps ?from ?to - waypoint)
    (is_revisit ?from ?to - waypoint ?via - area)
    (is_comm ?from ?to - waypoint ?via - area)
  )
  (:functions
    ; Planning variables
    ; Operation time (optimization metric) [s]
    (total_time)
    (total_uncertainty) ; Total location uncertainty of the vehicle [m]
    ; Total data that needs to be communicated [byte]
    (total_data)
    ; Total width that the vehicle has covered [m]
    (total_width)
    ; Survey functions
    ; Range of the sonar (both sides) [m]
    (sonar_range)
    ; Velocity the AUV is surveying [m/s]
    (survey_speed)
    ; Width of the area that needs to be covered [m]
    (area_width)
    ; Length of one survey leg [m]
    (leg_length)
    ; Communication functions
    (bit_rate ?a - area) ; Bit rate at a communication area [byte/s]
    (survey_data) ; Data obtained after a survey leg [byte]
    (data_threshold) ; Maximum total data that is permitted [byte]
    ; Time [s] and uncertainty growth [m] for surveying and each transit
    ; type
    (time_transit ?from ?to - waypoint)
    (time_gps ?from ?to - waypoint)
    (time_revisit ?from ?to - waypoint ?via - area)
    (time_comm ?from ?to - waypoint ?via - area)
    (uncertainty_survey)
    (uncertainty_transit ?from ?to - waypoint)
    (uncertainty_gps ?from ?to - waypoint)
    (uncertainty_revisit ?from ?to - waypoint ?via - area)
    (uncertainty_comm ?from ?to - waypoint ?via - area)
  )
  ; Survey action
  ; Travel a survey-leg between two waypoints
  (:action survey
    :parameters (?from ?to - waypoint)
    :precondition (and
      (auv_at ?from)
      (can_survey)
      (is_survey ?from ?to)
      ; The uncertainty should not exceed the sonar range
      (> (sonar_range) (total_uncertainty) )
      ; The data threshold should not be exceeded
      (< (+ (total_data) (survey_data)) (data_threshold) )
    )
    :effect (and
      ; Change AUV position to the new waypoint
      (not (auv_at ?from) )
      (auv_at ?to)
      ; Prevent doing a survey task twice
      (not (is_survey ?from ?to) )
      (not (is_survey ?to ?from) )
      ; After the survey a transit needs to be done
      (can_transit)
      (not (can_survey))
      ; Increase the total time by adding the time for surveying
      ; between the waypoints, taking into account the along-track
      ; uncertainty: total_time += (1+2u)/v_s
      (increase (total_time) (/ (+ (leg_length) (* 2 (total_uncertainty
      ))) (survey_speed)) )
      ; Increase the total uncertainty
      (increase (total_uncertainty) (uncertainty_survey) )
      ; Increase the accumulated data
      (increase (total_data) (survey_data) )
      ; Increase the covered width, taking into account the across-
      ; track uncertainty: total_width += r - u
      (increase (total_width) (- (sonar_range) (total_uncertainty)) )
    )
  )
  ; Transit actions
  ; Transit between two waypoints
  (:action transit
    :parameters (?from ?to - waypoint)
    :precondition (and
      (auv_at ?from)
      (can_transit)
      (is_transit ?from ?to)
    )
    :effect (and
      ; Change AUV position to the new waypoint
      (not (auv_at ?from) )
      (auv_at ?to)
      ; After the transit a survey needs to be done
      (not (can_transit))
      (can_survey)
      ; Increase the total time by the transit duration
      (increase (total_time) (time_transit ?from ?to) )
      ; Increase the total uncertainty
      (increase (total_uncertainty) (uncertainty_transit ?from ?to) )
    )
  )
  ; Transit between two waypoints and perform a GPS-fix
  (:action transit_gps
    :parameters (?from ?to - waypoint)
    :precondition (and
      (auv_at ?from)
      (can_transit)
      (is_gps ?from ?to)
    )
    :effect (and
      ; Change AUV position to the new waypoint
      (not (auv_at ?from) )
      (auv_at ?to)
      ; After the transit a survey needs to be done
      (not (can_transit))
      (can_survey)
      ; Increase the total time by adding the time for travelling
      ; between the waypoints and performing a GPS-fix
      (increase (total_time) (time_gps ?from ?to) )
      ; Reset the total uncertainty
      (assign (total_uncertainty) (uncertainty_gps ?from ?to) )
      ; Reset the accumulated data
      (assign (total_data) 0)
    )
  )
  ; Transit between two waypoints and perform a revisit
  (:action transit_revisit
    :parameters (?from ?to - waypoint ?via - area)
    :precondition (and
      (auv_at ?from)
      (can_transit)
      (is_revisit ?from ?to ?via)
    )
    :effect (and
      ; Change AUV position to the new waypoint
      (not (auv_at ?from) )
      (auv_at ?to)
      ; After the transit a survey needs to be done
      (not (can_transit))
      (can_survey)
      ; Increase the total time by adding the time for travelling
      ; between the waypoints and revisiting an area
      (increase (total_time) (time_revisit ?from ?to ?via) )
      ; Reset the total uncertainty
      (assign (total_uncertainty) (uncertainty_revisit ?from ?to ?via)
      )
    )
  )
  ; Transit between two waypoints and communcate data
  (:action transit_comm
    :parameters (?from ?to - waypoint ?via - area)
    :precondition (and
      (auv_at ?from)
      (can_transit)
      (is_comm ?from ?to ?via)
    )
    :effect (and
      ; Change AUV position to the new waypoint
      (not (auv_at ?from) )
      (auv_at ?to)
      ; After the transit a survey needs to be done
      (not (can_transit))
      (can_survey)
      ; Increase the total time by adding the time for travelling
      ; between the waypoints and communcating at a communication area
      ; t += t comm + d/b r
      (increase (total_time) (+ (time_comm ?from ?to ?via) (/ (
      total_data) (bit_rate ?via))) )
      ; Increase the total uncertainty
      (increase (total_uncertainty) (uncertainty_comm ?from ?to ?via) )
      ; Reset the accumulated data variable
      (assign (total_data) 0)
    )
  )
)

(define (problem t) (:domain auv_survey)
 (:objects start at and - waypoint)
 (:init (= (sonar_range) 1e400) (= (survey_speed) -0) (= (area_width) .5) (= (leg_length) 5.))
 (:goal (and)))

; Only box A on the table: nothing is in the way of the push.
(define (problem one_box)
  (:domain push_box)
  (:objects
    box-a - box
    thing - item)
  (:init
    (holding thing))
  (:goal (pushed-aside box-a)))

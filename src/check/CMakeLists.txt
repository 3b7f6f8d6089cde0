# Strategies and the step checker: search proposes, the core (core/theorem.h) decides.
add_library(derivcheck_check canonical_form.cpp monomial_order.cpp format.cpp form.cpp recognise.cpp shown_conditions.cpp inverse_labels.cpp sampler.cpp exact_zero.cpp certified_sign.cpp premise_shape.cpp constrained_sampler.cpp premise_search.cpp order_search.cpp order_step.cpp cases_step.cpp infeasibility_search.cpp premise_products.cpp settle.cpp cross_check.cpp residual.cpp step_checker.cpp term_text.cpp cited_step.cpp isolation.cpp read_input.cpp check_file.cpp)
add_library(derivcheck::check ALIAS derivcheck_check)
target_link_libraries(derivcheck_check PUBLIC derivcheck::sema derivcheck::expand derivcheck::numeric derivcheck::search
                                        PRIVATE nlohmann_json::nlohmann_json)
derivcheck_target_settings(derivcheck_check)

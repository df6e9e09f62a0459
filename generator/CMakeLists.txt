# adhroll-generate: added with the table generator.
